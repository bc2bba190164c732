// Built-ins of later RenderMan versions and of BMRT that no kernel of their
// own computes yet (docs/dialect.md, class 1): declared with their
// signatures, option lists included, so that shaders that call them
// compile; kernels_later.cpp answers each as a renderer without the
// feature does, with a warning once per call site. -std=ri32 knows none of
// them (kDialectOnly).
// The same prototype syntax as builtins_table.cpp.
#include "registry.h"

namespace sheen {

namespace {

struct Row {
    const char* prototype;
    uint32_t flags = kNoFlags;
};

// A lookup in a photon map or a shadow-like map: what the host's maps
// answer, per point.
constexpr uint32_t kMapLookup = kUsesTextures | kExtension | kDialectOnly;

const Row kRows[] = {
    // PRMan 11: irradiance or radiance from a photon map file at P, N
    // ("estimator", photons per lookup; "lookuptype", "irradiance" or
    // "radiance"; ...).
    {"color photonmap(string filename, point P, normal N, params...)", kMapLookup | kAlwaysVarying},
    {"color photonmap(string filename, point P, params...)", kMapLookup | kAlwaysVarying},
    // PRMan 11 and BMRT: the caustic light arriving at P from the caustic
    // photon map of the primitive.
    {"color caustic(point P, normal N)", kMapLookup | kAlwaysVarying},
    // PRMan: the shadow of an area light from a deep shadow or area shadow
    // map, as shadow() with a light's extent ("samples", "blur", "bias", ...).
    {"float areashadow(string mapname, point P, params...)", kMapLookup | kNeedsDerivatives},
    {"color areashadow(string mapname, point P, params...)", kMapLookup | kNeedsDerivatives},
    // RI 3.0 and 3.1 (removed in 3.2; Aqsis keeps it): the displacement of a
    // bump map along N, with the surface's tangents, at the point's own
    // texture coordinates, at (s, t) or over a quadrilateral of them, as
    // texture() has them; the options and the name's [channel] of texture().
    {"point bump(string name, normal N, vector dPds, vector dPdt, params...)", kMapLookup | kNeedsDerivatives},
    {"point bump(string name, normal N, vector dPds, vector dPdt, float s, float t, params...)",
     kMapLookup | kNeedsDerivatives},
    {"point bump(string name, normal N, vector dPds, vector dPdt, float s1, float t1, float s2, float t2, float s3, "
     "float t3, float s4, float t4, params...)",
     kMapLookup | kNeedsDerivatives},
    // PRMan 13.5 and 3Delight: light scattered under the surface to P from
    // the irradiance point cloud "filename" ("model", "scale", "ior",
    // "albedo", "diffusemeanfreepath", "irradiance", ...).
    {"color subsurface(point P, normal N, params...)", kMapLookup | kAlwaysVarying},
    // PRMan 15 and 3Delight: a Ptex map's channel (and the two after it, for
    // a color) on face `faceindex`, at the point's own face coordinates
    // ("blur", "filter", "fill", ...).
    {"float ptexture(string filename, float channel, float faceindex, params...)", kMapLookup | kNeedsDerivatives},
    {"color ptexture(string filename, float channel, float faceindex, params...)", kMapLookup | kNeedsDerivatives},
    // The experimental point-based global illumination of a research fork
    // of Aqsis (karstenda/aqsis, libs/slcomp/parse/funcdef.cpp), whose
    // examples call it: the light arriving at P from the diffuse and
    // non-diffuse point clouds ("diffuse_ptc", "nondiffuse_ptc",
    // "maxsolidangle", "microbufres", "phong", ...), and the bakes that
    // write those clouds. Each signature is one of the fork's tables, which
    // changed as it grew.
    {"color indirect(point P, normal N, vector I, float samples, params...)", kMapLookup | kAlwaysVarying},
    {"color indirect(string diffusecloud, string nondiffusecloud, point P, normal N, vector I, params...)",
     kMapLookup | kAlwaysVarying},
    {"color bake3d_brdf(string filename, string displaychannels, point P, normal N, params...)",
     kMapLookup | kAlwaysVarying},
    {"color bake3d_brdf(string filename, point P, normal N, vector I, params...)", kMapLookup | kAlwaysVarying},
    {"color bake3d_diffuse(string filename, point P, normal N, color C, float area, params...)",
     kMapLookup | kAlwaysVarying},
    {"color bake3d_nondiffuse(string filename, point P, normal N, color C, float area, params...)",
     kMapLookup | kAlwaysVarying},
};

}  // namespace

void declare_later_builtins(BuiltinRegistry& registry) {
    for (const Row& row : kRows) registry.declare(row.prototype, row.flags);
}

}  // namespace sheen
