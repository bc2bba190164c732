#include "image_output.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/deepdata.h>

#include <cstdio>
#include <OpenImageIO/imageio.h>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

namespace sheen::render {

namespace {

std::string extension(const std::string& file) {
    std::string ext = std::filesystem::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// Formats whose files carry a data window inside a larger display window:
// OpenEXR and TIFF, by the name's extension or the format the writer is
// told (a "zfile" or "deepshad" Display is OpenEXR whatever its name).
bool has_data_window(const OutputImage& image) {
    if (image.file_format == "openexr" || image.file_format == "tiff") return true;
    std::string ext = extension(image.file);
    return ext == ".exr" || ext == ".sxr" || ext == ".tif" || ext == ".tiff";
}

}  // namespace

bool float_format(const std::string& file) {
    std::string ext = extension(file);
    return ext == ".exr" || ext == ".sxr" || ext == ".hdr" || ext == ".pfm";
}

bool write_image(const OutputImage& image, std::string& error) {
    OIIO::TypeDesc type = image.format == OutputImage::Format::UInt8    ? OIIO::TypeDesc::UINT8
                          : image.format == OutputImage::Format::UInt16 ? OIIO::TypeDesc::UINT16
                                                                        : OIIO::TypeDesc::FLOAT;
    int nch = int(image.channels.size());
    OIIO::ImageSpec spec(image.width, image.height, nch, type);
    spec.channelnames = image.channels;
    spec.alpha_channel = -1;
    spec.z_channel = -1;
    for (int c = 0; c < nch; ++c) {
        if (image.channels[size_t(c)] == "A") spec.alpha_channel = c;
        if (image.channels[size_t(c)] == "Z") spec.z_channel = c;
    }
    bool cropped = image.x != 0 || image.y != 0 || image.width != image.full_width || image.height != image.full_height;
    if (has_data_window(image)) {
        spec.x = image.x, spec.y = image.y;
        spec.full_x = 0, spec.full_y = 0;
        spec.full_width = image.full_width, spec.full_height = image.full_height;
    } else if (cropped) {
        spec.attribute("sheen:dataorigin", fmt::format("{} {} {} {}", image.x, image.y, image.full_width, image.full_height));
    }
    spec.deep = !image.deep.empty();
    spec.attribute("Software", "Sheen slrender");
    if (image.world_to_camera) spec.attribute("worldtocamera", OIIO::TypeMatrix, image.world_to_camera->data());
    if (image.world_to_screen) spec.attribute("worldtoscreen", OIIO::TypeMatrix, image.world_to_screen->data());
    auto out = OIIO::ImageOutput::create(image.file_format.empty() ? image.file : image.file_format);
    if (!out) {
        error = fmt::format("cannot write '{}': {}", image.file, OIIO::geterror());
        return false;
    }
    if (!out->open(image.file, spec)) {
        error = fmt::format("cannot write '{}': {}", image.file, out->geterror());
        return false;
    }
    if (!image.deep.empty()) {
        // Deep samples: as they are, floats.
        OIIO::DeepData deep;
        deep.init(spec);
        for (size_t p = 0; p < image.deep.size(); ++p) {
            const auto& samples = image.deep[p];
            deep.set_samples(int64_t(p), int(samples.size()));
            for (size_t k = 0; k < samples.size(); ++k)
                for (int c = 0; c < 2; ++c) deep.set_deep_value(int64_t(p), c, int(k), samples[k][size_t(c)]);
        }
        bool ok = out->write_deep_image(deep);
        if (!ok) error = fmt::format("cannot write '{}': {}", image.file, out->geterror());
        out->close();
        return ok;
    }
    // The pixels are floats already quantized (or not): convert to the file's type.
    std::vector<float> data = image.pixels;
    if (type != OIIO::TypeDesc::FLOAT) {
        // Integer formats: OIIO maps [0,1] to the type's range; the values
        // here are quantized integers, so scale them back to [0,1] exactly.
        float one = type == OIIO::TypeDesc::UINT8 ? 255.f : 65535.f;
        for (float& v : data) v /= one;
    }
    bool ok = out->write_image(OIIO::TypeDesc::FLOAT, data.data());
    if (!ok) error = fmt::format("cannot write '{}': {}", image.file, out->geterror());
    out->close();
    return ok;
}

namespace {

// make_texture's settings for a map: MIP filter, wrap modes, output format.
OIIO::ImageSpec map_config(const MapSettings& settings, const std::string& map) {
    OIIO::ImageSpec config;
    // RI's filter names (box, triangle, catmull-rom, b-spline, gaussian, sinc) are OpenImageIO's too.
    config.attribute("maketx:filtername", settings.filter);
    auto wrap = [](const std::string& w) { return w == "periodic" ? "periodic" : w == "clamp" ? "clamp" : "black"; };
    config.attribute("wrapmodes", fmt::format("{},{}", wrap(settings.swrap), wrap(settings.twrap)));
    // A name OpenImageIO does not know by its extension (".shad", ".z") is written as TIFF, as maketx's .tx are.
    if (!OIIO::ImageOutput::create(map)) {
        OIIO::geterror();  // the failed guess is not this call's error
        config.attribute("maketx:fileformatname", "tiff");
    }
    return config;
}

}  // namespace

bool make_map(MapKind kind, const std::string& picture, const std::string& map, const MapSettings& settings,
              std::string& error) {
    OIIO::ImageSpec config = map_config(settings, map);
    OIIO::ImageBufAlgo::MakeTextureMode mode = kind == MapKind::Shadow               ? OIIO::ImageBufAlgo::MakeTxShadow
                                               : kind == MapKind::LatLongEnvironment ? OIIO::ImageBufAlgo::MakeTxEnvLatl
                                                                                     : OIIO::ImageBufAlgo::MakeTxTexture;
    if (kind == MapKind::Shadow) {
        // A depth image without its camera would give a map shadow() cannot place.
        auto in = OIIO::ImageInput::open(picture);
        if (!in) {
            error = fmt::format("cannot read '{}': {}", picture, OIIO::geterror());
            return false;
        }
        if (!in->spec().find_attribute("worldtocamera") || !in->spec().find_attribute("worldtoscreen")) {
            error = fmt::format("'{}' has no worldtocamera and worldtoscreen matrices: not a depth image of a camera",
                                picture);
            return false;
        }
    }
    std::ostringstream log;
    if (!OIIO::ImageBufAlgo::make_texture(mode, picture, map, config, &log)) {
        error = fmt::format("cannot make '{}' from '{}': {}", map, picture, OIIO::geterror());
        return false;
    }
    return true;
}

bool make_cube_face_environment(const std::array<std::string, 6>& faces, const std::string& map, float fov,
                                const MapSettings& settings, std::string& error) {
    std::array<OIIO::ImageBuf, 6> in;
    for (size_t f = 0; f < 6; ++f) {
        in[f].reset(faces[f]);
        if (!in[f].read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
            error = fmt::format("cannot read '{}': {}", faces[f], in[f].geterror());
            return false;
        }
        if (in[f].nchannels() != in[0].nchannels()) {
            error = fmt::format("'{}' has {} channels, '{}' {}", faces[f], in[f].nchannels(), faces[0], in[0].nchannels());
            return false;
        }
    }
    // RI 3.2's faces (forward, up, right): px (+X, +Y, -Z), nx (-X, +Y, +Z),
    // py (+Y, -Z, +X), ny (-Y, +Z, +X), pz (+Z, +Y, +X), nz (-Z, +Y, -X);
    // `fov` is each face's full field of view.
    static const glm::vec3 axes[6][3] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, {{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                         {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}}, {{0, -1, 0}, {0, 0, 1}, {1, 0, 0}},
                                         {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}},  {{0, 0, -1}, {0, 1, 0}, {-1, 0, 0}}};
    float half = std::tan(fov * 0.5f * 3.14159265f / 180.f);
    int side = in[0].spec().width, nch = in[0].nchannels();
    OIIO::ImageSpec spec(4 * side, 2 * side, nch, OIIO::TypeDesc::FLOAT);
    spec.channelnames = in[0].spec().channelnames;
    OIIO::ImageBuf latlong(spec);
    std::vector<float> pixel(static_cast<size_t>(nch));
    const float pi = 3.14159265f;
    for (int j = 0; j < spec.height; ++j)
        for (int i = 0; i < spec.width; ++i) {
            // OpenImageIO's lat-long layout (y up): s = atan2(-x, z) / 2pi + 1/2, t = 1/2 - latitude / pi.
            float phi = ((float(i) + 0.5f) / float(spec.width) - 0.5f) * 2 * pi;
            float lat = (0.5f - (float(j) + 0.5f) / float(spec.height)) * pi;
            glm::vec3 d(-std::sin(phi) * std::cos(lat), std::sin(lat), std::cos(phi) * std::cos(lat));
            // The face the direction's largest component points at.
            int axis = 0;
            for (int c = 1; c < 3; ++c)
                if (std::abs(d[c]) > std::abs(d[axis])) axis = c;
            int face = 2 * axis + (d[axis] < 0 ? 1 : 0);
            float forward = glm::dot(d, axes[face][0]), up = glm::dot(d, axes[face][1]), right = glm::dot(d, axes[face][2]);
            float s = 0.5f * (right / forward / half + 1), t = 0.5f * (1 - up / forward / half);
            in[size_t(face)].interppixel_NDC(s, t, pixel.data(), OIIO::ImageBuf::WrapClamp);
            latlong.setpixel(i, j, pixel.data());
        }
    std::ostringstream log;
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxEnvLatl, latlong, map, map_config(settings, map),
                                          &log)) {
        error = fmt::format("cannot make '{}': {}", map, OIIO::geterror());
        return false;
    }
    return true;
}

namespace {

// A tile read for --merge, and where its pixels go in the frame.
struct Tile {
    std::string file;
    std::unique_ptr<OIIO::ImageBuf> image;
    int x = 0, y = 0, full_width = 0, full_height = 0;
};

bool read_tile(const std::string& file, Tile& tile, std::string& error) {
    tile.file = file;
    tile.image = std::make_unique<OIIO::ImageBuf>(file);
    if (!tile.image->read(0, 0, true)) {
        error = fmt::format("cannot read '{}': {}", file, tile.image->geterror());
        return false;
    }
    const OIIO::ImageSpec& spec = tile.image->spec();
    tile.x = spec.x, tile.y = spec.y, tile.full_width = spec.full_width, tile.full_height = spec.full_height;
    std::string origin = spec.get_string_attribute("sheen:dataorigin");
    if (!origin.empty() &&
        std::sscanf(origin.c_str(), "%d %d %d %d", &tile.x, &tile.y, &tile.full_width, &tile.full_height) != 4) {
        error = fmt::format("'{}': bad sheen:dataorigin \"{}\"", file, origin);
        return false;
    }
    return true;
}

// Deep tiles (deep shadow maps): the frame's sample counts are set first,
// then each pixel's samples copied, so every value keeps its bits.
void merge_deep(OIIO::ImageBuf& frame, const std::vector<Tile>& tiles) {
    const OIIO::ImageSpec& fs = frame.spec();
    std::vector<unsigned int> counts(size_t(fs.width) * size_t(fs.height), 0);
    for (const Tile& t : tiles) {
        const OIIO::ImageSpec& s = t.image->spec();
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x)
                counts[size_t(t.y + y) * size_t(fs.width) + size_t(t.x + x)] =
                    unsigned(t.image->deep_samples(s.x + x, s.y + y));
    }
    frame.deepdata()->set_all_samples(counts);
    for (const Tile& t : tiles) {
        const OIIO::ImageSpec& s = t.image->spec();
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x) frame.copy_deep_pixel(t.x + x, t.y + y, 0, *t.image, s.x + x, s.y + y, 0);
    }
}

}  // namespace

bool merge_tiles(const std::string& out, const std::vector<std::string>& names, std::string& error) {
    std::vector<Tile> tiles(names.size());
    for (size_t k = 0; k < names.size(); ++k)
        if (!read_tile(names[k], tiles[k], error)) return false;
    if (tiles.empty()) {
        error = "no tiles to merge";
        return false;
    }
    const OIIO::ImageSpec& first = tiles[0].image->spec();
    OIIO::ImageSpec fs = first;
    fs.x = fs.y = 0;
    fs.width = tiles[0].full_width, fs.height = tiles[0].full_height;
    fs.full_x = fs.full_y = 0;
    fs.full_width = fs.width, fs.full_height = fs.height;
    fs.erase_attribute("sheen:dataorigin");
    for (const Tile& t : tiles) {
        const OIIO::ImageSpec& s = t.image->spec();
        if (t.full_width != fs.width || t.full_height != fs.height || s.nchannels != first.nchannels ||
            s.format != first.format || s.deep != first.deep || s.channelnames != first.channelnames) {
            error = fmt::format("'{}' does not match the other tiles (size, channels, type or depth)", t.file);
            return false;
        }
        if (t.x < 0 || t.y < 0 || t.x + s.width > fs.width || t.y + s.height > fs.height) {
            error = fmt::format("'{}' lies outside its {} x {} frame", t.file, fs.width, fs.height);
            return false;
        }
    }
    OIIO::ImageBuf frame(fs);
    if (first.deep) {
        merge_deep(frame, tiles);
    } else {
        OIIO::ImageBufAlgo::zero(frame);
        for (const Tile& t : tiles) {
            // Copied in the file's own type: no conversion, so the result holds the tiles' bits.
            const OIIO::ImageSpec& s = t.image->spec();
            std::vector<unsigned char> pixels(s.image_bytes());
            OIIO::ROI to(t.x, t.x + s.width, t.y, t.y + s.height, 0, 1, 0, s.nchannels);
            if (!t.image->get_pixels(t.image->roi(), s.format, pixels.data()) ||
                !frame.set_pixels(to, s.format, pixels.data())) {
                error = fmt::format("cannot place '{}': {}", t.file, frame.geterror());
                return false;
            }
        }
    }
    // In the tiles' own format whatever the name (a deep shadow map's
    // ".dsm", a depth pass's ".z", which OpenImageIO would take for IFF):
    // the frame is the tiles' pixels, not a conversion of them.
    if (!frame.write(out, OIIO::TypeUnknown, tiles[0].image->file_format_name())) {
        error = fmt::format("cannot write '{}': {}", out, frame.geterror());
        return false;
    }
    return true;
}

}  // namespace sheen::render
