#include "callback_rays.h"

#include "cone_sampling.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <vector>

namespace sheen {

namespace {

using PerRayQuery = void (*)(void*, int, const float*, const float*, const sheen_ray_options*, float*);

// Three planes of count values, one after the other, as the callbacks take them.
std::vector<float> packed(const std::array<std::vector<float>, 3>& planes, int count) {
    std::vector<float> out(3 * size_t(count));
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < count; ++i) out[size_t(c) * size_t(count) + size_t(i)] = planes[size_t(c)][size_t(i)];
    return out;
}

void unpack(const std::vector<float>& from, int count, std::array<std::vector<float>, 3>& planes) {
    for (int c = 0; c < 3; ++c)
        planes[size_t(c)].assign(from.begin() + ptrdiff_t(c * count), from.begin() + ptrdiff_t((c + 1) * count));
}

// The C view of the options; valid while `o` lives.
sheen_ray_options c_options(const RayOptions& o) {
    sheen_ray_options c{};
    c.samples = o.samples;
    c.maxdist = o.maxdist;
    c.bias = o.bias;
    c.hitsides = o.hitsides == HitSides::Front  ? SHEEN_HIT_FRONT
                 : o.hitsides == HitSides::Back ? SHEEN_HIT_BACK
                                                : SHEEN_HIT_BOTH;
    c.coneangle = o.coneangle;
    c.label = o.label.c_str();
    c.subset = o.subset.c_str();
    return c;
}

// Asks one of the callbacks that take a point and a direction per ray
// (occlusion, indirectdiffuse, transmission) for `comps` planes of answers;
// without the callback every answer is `absent`.
std::vector<float> per_ray(PerRayQuery query, const sheen_rays& rays, const RayBatch& batch, const RayOptions& o,
                           int comps, float absent) {
    std::vector<float> out(size_t(comps) * size_t(batch.count), absent);
    if (!query || batch.count == 0) return out;
    sheen_ray_options c = c_options(o);
    query(rays.user, batch.count, packed(batch.origin, batch.count).data(),
          packed(batch.direction, batch.count).data(), &c, out.data());
    return out;
}

}  // namespace

void CallbackRays::intersect(const RayBatch& rays, const RayOptions& o, RayHits& hits) {
    hits.resize(rays.count);
    if (!rays_.intersect || rays.count == 0) return;
    std::vector<float> P(3 * size_t(rays.count)), N(3 * size_t(rays.count));
    sheen_ray_options c = c_options(o);
    rays_.intersect(rays_.user, rays.count, packed(rays.origin, rays.count).data(),
                    packed(rays.direction, rays.count).data(), &c, hits.distance.data(), P.data(), N.data());
    unpack(P, rays.count, hits.P);
    unpack(N, rays.count, hits.N);
}

void CallbackRays::shade(const RayBatch& rays, const RayOptions& o, RayType, std::vector<RayOutput>& outputs,
                         RayHits& hits) {
    for (RayOutput& v : outputs) {
        v.values.assign(size_t(v.comps) * size_t(rays.count), 0.f);
        v.found.assign(size_t(rays.count), 0);
    }
    intersect(rays, o, hits);
    if (!rays_.trace || rays.count == 0) return;
    std::vector<float> distance(size_t(rays.count), kRayMiss), rgb(3 * size_t(rays.count), 0.f);
    sheen_ray_options c = c_options(o);
    rays_.trace(rays_.user, rays.count, packed(rays.origin, rays.count).data(),
                packed(rays.direction, rays.count).data(), &c, distance.data(), rgb.data());
    for (int r = 0; r < rays.count; ++r) {
        hits.distance[size_t(r)] = distance[size_t(r)];
        if (distance[size_t(r)] >= kRayMiss || rays_.intersect) continue;
        // Without intersect, the hit position is where the distance puts it.
        auto at = [&](const std::array<std::vector<float>, 3>& planes) {
            return glm::vec3(planes[0][size_t(r)], planes[1][size_t(r)], planes[2][size_t(r)]);
        };
        glm::vec3 d = at(rays.direction);
        float len = glm::length(d);
        glm::vec3 hit = at(rays.origin) + (len > 0 ? d / len : glm::vec3(0.f)) * distance[size_t(r)];
        for (int k = 0; k < 3; ++k) hits.P[size_t(k)][size_t(r)] = hit[k];
    }
    for (RayOutput& v : outputs) {
        if (v.name != "Ci" || v.comps != 3) continue;
        for (int r = 0; r < rays.count; ++r) {
            if (distance[size_t(r)] >= kRayMiss) continue;
            for (int k = 0; k < 3; ++k)
                v.values[size_t(k) * size_t(rays.count) + size_t(r)] = rgb[size_t(k) * size_t(rays.count) + size_t(r)];
            v.found[size_t(r)] = 1;
        }
    }
}

void CallbackRays::cone_rays(const RayBatch& axes, float angle, int samples, RayBatch& out) {
    rays_around(axes, samples, hammersley, uniform_in_cone(angle), out);
}

void CallbackRays::occlusion(const RayBatch& at, const RayOptions& o, std::vector<float>& occluded) {
    occluded = per_ray(rays_.occlusion, rays_, at, o, 1, 0.f);
}

void CallbackRays::indirectdiffuse(const RayBatch& at, const RayOptions& o, std::array<std::vector<float>, 3>& rgb) {
    unpack(per_ray(rays_.indirectdiffuse, rays_, at, o, 3, 0.f), at.count, rgb);
}

void CallbackRays::transmission(const RayBatch& segments, const RayOptions& o,
                                std::array<std::vector<float>, 3>& rgb) {
    unpack(per_ray(rays_.transmission, rays_, segments, o, 3, 1.f), segments.count, rgb);
}

}  // namespace sheen
