// The ray queries: trace, rayhittest, visibility, occlusion,
// indirectdiffuse, transmission, and the state of the ray being shaded
// (raylevel, isindirectray, isshadowray, rayinfo). Each kernel gathers the
// active points' rays into one batch and asks the host's RayHost once per
// grid (ray_host.h). Without a ray tracer they answer the defaults of
// docs/rays.md, with one warning per process.
#include "kernel_table.h"
#include "ray_host.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <numbers>

namespace sheen {

const char* ray_type_name(RayType t) {
    switch (t) {
    case RayType::Camera: return "camera";
    case RayType::Specular: return "specular";
    case RayType::Diffuse: return "diffuse";
    case RayType::Transmission: return "transmission";
    }
    return "camera";
}

void RayBatch::resize(int n) {
    count = n;
    point.resize(size_t(n));
    for (int c = 0; c < 3; ++c) origin[size_t(c)].resize(size_t(n)), direction[size_t(c)].resize(size_t(n));
}

void RayBatch::set(int r, int pt, const float o[3], const float d[3]) {
    point[size_t(r)] = pt;
    for (int c = 0; c < 3; ++c) origin[size_t(c)][size_t(r)] = o[c], direction[size_t(c)][size_t(r)] = d[c];
}

void RayHits::resize(int n) {
    distance.assign(size_t(n), kRayMiss);
    for (int c = 0; c < 3; ++c) P[size_t(c)].assign(size_t(n), 0.f), N[size_t(c)].assign(size_t(n), 0.f);
}

namespace {
std::atomic<bool> g_warned{false};
}  // namespace

RayHost* ray_host_or_warn(KernelContext& ctx) {
    RayHost* h = ctx.services->rays();
    if (!h && !g_warned.exchange(true))
        ctx.warning("this host has no ray tracer: ray queries answer their defaults (no hit, no occlusion, "
                    "black, full transmission, ray level 0)");
    return h;
}

namespace {

RayHost* ray_host(KernelContext& ctx) { return ray_host_or_warn(ctx); }

void fill(const KernelContext& ctx, const Arg& r, float value) {
    for_result_points(ctx, r, [&](int i) {
        for (int c = 0; c < r.comps; ++c) r.at(c, i) = value;
    });
}

}  // namespace

bool is_ray_option(const std::string& n) {
    for (const char* o : {"samples", "maxdist", "bias", "coneangle", "label", "subset", "hitsides"})
        if (n == o) return true;
    return false;
}

// Reads the "name", value pairs from operand `first` on (ray_host.h's
// RayOptions); an unknown name or a value of the wrong type is reported.
RayOptions ray_options(KernelContext& ctx, int first) {
    RayOptions o;
    for (int k = first; k + 1 < ctx.nargs; k += 2) {
        const Arg &name = ctx.arg(k), &value = ctx.arg(k + 1);
        if (!name.type.is_string()) continue;
        const std::string& n = *name.str(0);
        if (n.find(':') != std::string::npos) continue;  // gather's outputs ("surface:Ci", "ray:length")
        bool number = value.type.is_float(), string = value.type.is_string();
        float f = number ? value.at(0, 0) : 0.f;
        const std::string s = string ? *value.str(0) : std::string();
        if (n == "samples" && number) o.samples = std::max(1, int(f));
        else if (n == "maxdist" && number) o.maxdist = f > 0 ? f : kRayMiss;
        else if (n == "bias" && number) o.bias = f;
        else if (n == "coneangle" && number) o.coneangle = f;
        else if (n == "label" && string) o.label = s;
        else if (n == "subset" && string) o.subset = s;
        else if (n == "hitsides" && string && (s == "front" || s == "back" || s == "both"))
            o.hitsides = s == "front" ? HitSides::Front : s == "back" ? HitSides::Back : HitSides::Both;
        else if (n == "hitsides" && string)
            ctx.warning(fmt::format("hitsides \"{}\": expected \"front\", \"back\" or \"both\"; \"both\" is used", s));
        else if (is_ray_option(n))
            ctx.warning(fmt::format("ray option '{}' has a value of the wrong type; ignored", n));
        else
            ctx.warning(fmt::format("unknown ray option '{}'; ignored", n));
        if (value.varying || name.varying)
            ctx.warning(fmt::format("ray option '{}' is varying; the first point's value is used", n));
    }
    return o;
}

namespace {

// The rays from (org, dir) of the points a result `r` is written at: one ray
// per active point, or one when r is uniform.
RayBatch batch_of(const KernelContext& ctx, const Arg& r, const Arg& org, const Arg& dir, bool dir_is_target = false) {
    RayBatch b;
    int n = 0;
    for_result_points(ctx, r, [&](int) { ++n; });
    b.resize(n);
    int k = 0;
    for_result_points(ctx, r, [&](int i) {
        float o[3], d[3];
        for (int c = 0; c < 3; ++c) {
            o[c] = org.at(c, i);
            d[c] = dir_is_target ? dir.at(c, i) - o[c] : dir.at(c, i);
        }
        b.set(k++, i, o, d);
    });
    return b;
}

// What trace() asks of the hit point's shader: the colour it leaves in Ci.
std::vector<RayOutput> seen_colour() {
    std::vector<RayOutput> outputs(1);
    outputs[0].name = "Ci";
    outputs[0].type = TypeDesc(BaseType::Color);
    outputs[0].comps = 3;
    return outputs;
}

// An output argument of a ray query at point i: written where the result
// is, unless it is uniform and the result varying (the point's answer
// cannot be the grid's).
void put(const Arg& out, const Arg& result, int i, int c, float value) {
    if (out.varying || !result.varying) out.at(c, i) = value;
}

// color trace(point P, vector R, params...): the colour the reflected ray sees.
void trace_color(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    RayHost* h = ray_host(ctx);
    if (!h) return fill(ctx, r, 0.f);
    RayOptions o = ray_options(ctx, 3);
    RayBatch rays = batch_of(ctx, r, ctx.arg(1), ctx.arg(2));
    std::vector<RayOutput> outputs = seen_colour();
    RayHits hits;
    h->shade(rays, o, RayType::Specular, outputs, hits);
    for (int k = 0; k < rays.count; ++k)
        for (int c = 0; c < 3; ++c) r.at(c, rays.point[size_t(k)]) = outputs[0].values[size_t(c * rays.count + k)];
}

// float trace(point P, vector R, params...): the distance to the hit.
void trace_distance(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    RayHost* h = ray_host(ctx);
    if (!h) return fill(ctx, r, kRayMiss);
    RayBatch rays = batch_of(ctx, r, ctx.arg(1), ctx.arg(2));
    RayHits hits;
    h->intersect(rays, ray_options(ctx, 3), hits);
    for (int k = 0; k < rays.count; ++k) r.at(0, rays.point[size_t(k)]) = hits.distance[size_t(k)];
}

// float rayhittest(point P, vector dir, output point Ph, output normal Nh, params...):
// the hit distance; Ph and Nh are the hit and its normal, left as they were on a miss.
void rayhittest(KernelContext& ctx) {
    const Arg &r = ctx.arg(0), &Ph = ctx.arg(3), &Nh = ctx.arg(4);
    RayHost* h = ray_host(ctx);
    if (!h) return fill(ctx, r, kRayMiss);
    RayBatch rays = batch_of(ctx, r, ctx.arg(1), ctx.arg(2));
    RayHits hits;
    h->intersect(rays, ray_options(ctx, 5), hits);
    for (int k = 0; k < rays.count; ++k) {
        int i = rays.point[size_t(k)];
        r.at(0, i) = hits.distance[size_t(k)];
        if (!hits.hit(k)) continue;
        for (int c = 0; c < 3; ++c) {
            put(Ph, r, i, c, hits.P[size_t(c)][size_t(k)]);
            put(Nh, r, i, c, hits.N[size_t(c)][size_t(k)]);
        }
    }
}

// float fulltrace(point P, vector R, output color hitcolor, output float hitdist,
// output point Phit, output vector Nhit, output point Pmiss, output vector Rmiss):
// BMRT's trace and rayhittest in one ray. A hit writes what the ray sees, the
// distance, the hit and its normal; a miss writes black, the miss distance, and
// the ray itself as Pmiss and Rmiss. The result is 1 on a hit, 0 on a miss.
void fulltrace(KernelContext& ctx) {
    const Arg &r = ctx.arg(0), &P = ctx.arg(1), &R = ctx.arg(2), &C = ctx.arg(3), &dist = ctx.arg(4);
    const Arg &Ph = ctx.arg(5), &Nh = ctx.arg(6), &Pm = ctx.arg(7), &Rm = ctx.arg(8);
    RayHost* h = ray_host(ctx);
    RayBatch rays = batch_of(ctx, r, P, R);
    std::vector<RayOutput> outputs = seen_colour();
    RayHits hits;
    if (h) {
        h->shade(rays, RayOptions{}, RayType::Specular, outputs, hits);
    } else {
        hits.resize(rays.count);
        std::fill(hits.distance.begin(), hits.distance.end(), kRayMiss);
        outputs[0].values.assign(size_t(3 * rays.count), 0.f);
    }
    for (int k = 0; k < rays.count; ++k) {
        int i = rays.point[size_t(k)];
        bool hit = hits.hit(k);
        r.at(0, i) = hit ? 1.f : 0.f;
        put(dist, r, i, 0, hits.distance[size_t(k)]);
        for (int c = 0; c < 3; ++c) {
            put(C, r, i, c, outputs[0].values[size_t(c * rays.count + k)]);
            if (hit) {
                put(Ph, r, i, c, hits.P[size_t(c)][size_t(k)]);
                put(Nh, r, i, c, hits.N[size_t(c)][size_t(k)]);
            } else {
                put(Pm, r, i, c, P.at(c, i));
                put(Rm, r, i, c, R.at(c, i));
            }
        }
    }
}

// float visibility(point P1, point P2, params...): 1 when nothing lies between them.
void visibility(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    RayHost* h = ray_host(ctx);
    if (!h) return fill(ctx, r, 1.f);
    RayOptions o = ray_options(ctx, 3);
    RayBatch rays = batch_of(ctx, r, ctx.arg(1), ctx.arg(2), true);
    RayHits hits;
    // One ray per segment, stopping short of P2 by the bias so P2's own surface does not count.
    float bias = o.bias >= 0 ? o.bias : 1e-4f;
    h->intersect(rays, o, hits);
    for (int k = 0; k < rays.count; ++k) {
        float len = std::hypot(rays.direction[0][size_t(k)], rays.direction[1][size_t(k)], rays.direction[2][size_t(k)]);
        r.at(0, rays.point[size_t(k)]) = hits.distance[size_t(k)] < len - bias ? 0.f : 1.f;
    }
}

// The host, options and points of occlusion(P, N, samples, params...) and
// indirectdiffuse(...); nullptr, the result black, without a ray tracer.
RayHost* sampled_query(KernelContext& ctx, RayOptions& o, RayBatch& at) {
    RayHost* h = ray_host(ctx);
    if (!h) {
        fill(ctx, ctx.arg(0), 0.f);
        return nullptr;
    }
    o = ray_options(ctx, 4);
    o.samples = std::max(1, int(ctx.arg(3).at(0, 0)));
    at = batch_of(ctx, ctx.arg(0), ctx.arg(1), ctx.arg(2));
    return h;
}

void occlusion(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    RayOptions o;
    RayBatch at;
    RayHost* h = sampled_query(ctx, o, at);
    if (!h) return;
    std::vector<float> occ;
    h->occlusion(at, o, occ);
    for (int k = 0; k < at.count; ++k) r.at(0, at.point[size_t(k)]) = occ[size_t(k)];
}

void indirectdiffuse(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    RayOptions o;
    RayBatch at;
    RayHost* h = sampled_query(ctx, o, at);
    if (!h) return;
    std::array<std::vector<float>, 3> rgb;
    h->indirectdiffuse(at, o, rgb);
    for (int k = 0; k < at.count; ++k)
        for (int c = 0; c < 3; ++c) r.at(c, at.point[size_t(k)]) = rgb[size_t(c)][size_t(k)];
}

// color transmission(point Psrc, point Pdst, params...).
void transmission(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    RayHost* h = ray_host(ctx);
    if (!h) return fill(ctx, r, 1.f);
    RayOptions o = ray_options(ctx, 3);
    RayBatch seg = batch_of(ctx, r, ctx.arg(1), ctx.arg(2), true);
    std::array<std::vector<float>, 3> rgb;
    h->transmission(seg, o, rgb);
    for (int k = 0; k < seg.count; ++k)
        for (int c = 0; c < 3; ++c) r.at(c, seg.point[size_t(k)]) = rgb[size_t(c)][size_t(k)];
}

// ---- the ray being shaded ---------------------------------------------------------------

// What rayinfo and its short forms read at point i: the host's state of the
// rays being shaded, or a camera ray from the eye (E) along I.
struct RayAt {
    int depth = 0;
    RayType type = RayType::Camera;
    float origin[3] = {0, 0, 0}, direction[3] = {0, 0, 1};
    float length = 0;
    std::string label;
};

RayAt ray_at(KernelContext& ctx, int i) {
    RayAt a;
    RayHost* h = ctx.services->rays();
    if (const RayStates* s = h ? h->shading_rays() : nullptr; s && size_t(i) < s->depth.size()) {
        a.depth = s->depth[size_t(i)];
        a.type = s->type[size_t(i)];
        for (int c = 0; c < 3; ++c)
            a.origin[c] = s->origin[size_t(c)][size_t(i)], a.direction[c] = s->direction[size_t(c)][size_t(i)];
        a.length = s->length[size_t(i)];
        if (size_t(i) < s->label.size()) a.label = s->label[size_t(i)];
        return a;
    }
    const Arg* E = ctx.services->global("E");
    const Arg* I = ctx.services->global("I");
    float len = 0;
    for (int c = 0; c < 3; ++c) {
        a.origin[c] = E ? E->at(c, i) : 0.f;
        a.direction[c] = I ? I->at(c, i) : 0.f;
        len += a.direction[c] * a.direction[c];
    }
    a.length = std::sqrt(len);
    if (a.length > 0)
        for (float& d : a.direction) d /= a.length;
    return a;
}

template <class F>
void ray_state(KernelContext& ctx, F&& value) {
    const Arg& r = ctx.arg(0);
    for_result_points(ctx, r, [&](int i) { r.at(0, i) = value(ray_at(ctx, i)); });
}

void raylevel(KernelContext& ctx) { ray_state(ctx, [](const RayAt& a) { return float(a.depth); }); }
// BMRT's reading: any ray but a camera ray or a shadow ray is indirect.
void isindirectray(KernelContext& ctx) {
    ray_state(ctx, [](const RayAt& a) { return a.depth > 0 && a.type != RayType::Transmission ? 1.f : 0.f; });
}
void isshadowray(KernelContext& ctx) {
    ray_state(ctx, [](const RayAt& a) { return a.type == RayType::Transmission ? 1.f : 0.f; });
}

// float rayinfo(string name, output any variable): 1 and the value when the
// name is known and the variable's type fits; else 0, the variable untouched.
void rayinfo(KernelContext& ctx) {
    const Arg &r = ctx.arg(0), &name = ctx.arg(1), &out = ctx.arg(2);
    const std::string& n = *name.str(0);
    TypeDesc t = out.type;
    bool ok = (n == "depth" || n == "length") ? t.is_float()
              : (n == "type" || n == "label") ? t.is_string()
              : (n == "origin" || n == "direction") ? t.is_pointlike()
                                                    : false;
    for_result_points(ctx, r, [&](int i) {
        r.at(0, i) = ok ? 1.f : 0.f;
        if (!ok || (!out.varying && i > 0)) return;
        RayAt a = ray_at(ctx, i);
        if (n == "depth") out.at(0, i) = float(a.depth);
        else if (n == "length") out.at(0, i) = a.length;
        else if (n == "type") out.str(i) = intern(ray_type_name(a.type));
        else if (n == "label") out.str(i) = intern(a.label);
        else
            for (int c = 0; c < 3; ++c) out.at(c, i) = n == "origin" ? a.origin[c] : a.direction[c];
    });
}

// string raylabel() (Pixie): rayinfo("label")'s answer as a value.
void raylabel(KernelContext& ctx) {
    const Arg& r = ctx.arg(0);
    for_result_points(ctx, r, [&](int i) { r.str(i) = intern(ray_at(ctx, i).label); });
}

}  // namespace

bool traced_environment(KernelContext& ctx) {
    if (ctx.nargs < 3 || !ctx.arg(1).type.is_string() || !ctx.arg(2).type.is_pointlike()) return false;
    const std::string& name = *ctx.arg(1).str(0);
    if (name != "raytrace" && name != "reflection") return false;
    const Arg& r = ctx.arg(0);
    RayHost* h = ray_host(ctx);
    if (!h) {
        fill(ctx, r, 0.f);
        return true;
    }
    // The texture options that mean something here; the others are the map's.
    int samples = 1;
    float blur = 0;
    for (int k = 3; k + 1 < ctx.nargs; k += 2)
        if (ctx.arg(k).type.is_string() && ctx.arg(k + 1).type.is_float()) {
            if (*ctx.arg(k).str(0) == "samples") samples = std::max(1, int(ctx.arg(k + 1).at(0, 0)));
            if (*ctx.arg(k).str(0) == "blur") blur = std::max(0.f, ctx.arg(k + 1).at(0, 0));
        }
    const Arg* P = ctx.services->global("P");
    if (!P) {
        ctx.error("a ray-traced environment lookup needs P, which this grid does not bind");
        fill(ctx, r, 0.f);
        return true;
    }
    RayBatch axes = batch_of(ctx, r, *P, ctx.arg(2));
    RayBatch rays;
    h->cone_rays(axes, blur, samples, rays);
    std::vector<RayOutput> ci = seen_colour();
    RayHits hits;
    h->shade(rays, RayOptions{}, RayType::Specular, ci, hits);
    for (int a = 0; a < axes.count; ++a) {
        float sum[3] = {0, 0, 0}, hit = 0;
        for (int s = 0; s < samples; ++s) {
            int k = a * samples + s;
            hit += hits.hit(k) ? 1.f : 0.f;
            for (int c = 0; c < 3; ++c) sum[c] += ci[0].values[size_t(c * rays.count + k)];
        }
        int i = axes.point[size_t(a)];
        if (r.comps == 1) r.at(0, i) = hit / float(samples);
        else
            for (int c = 0; c < 3; ++c) r.at(c, i) = sum[c] / float(samples);
    }
    return true;
}

void register_ray_kernels(KernelTable& t) {
    t.add("trace", "cqq*", trace_color);
    t.add("trace", "fqq*", trace_distance);
    t.add("rayhittest", "fqqqq*", rayhittest);
    t.add("fulltrace", "fqqcfqqqq", fulltrace);
    t.add("visibility", "fqq*", visibility);
    t.add("occlusion", "fqqf*", occlusion);
    t.add("indirectdiffuse", "cqqf*", indirectdiffuse);
    t.add("transmission", "cqq*", transmission);
    t.add("raylevel", "f", raylevel);
    t.add("raydepth", "f", raylevel);
    t.add("raylabel", "s", raylabel);
    t.add("isindirectray", "f", isindirectray);
    t.add("isshadowray", "f", isshadowray);
    t.add("rayinfo", "fs*", rayinfo);
}

}  // namespace sheen
