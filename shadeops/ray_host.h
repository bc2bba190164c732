// What a host with a ray tracer answers: the ray queries of the shading
// language (trace, rayhittest, visibility, occlusion, indirectdiffuse,
// transmission, gather) and the state of the rays whose hits a grid shades
// (raylevel, isindirectray, isshadowray, rayinfo). Every query is batched:
// one call per instruction and grid with the active points' rays, never one
// per point. Kernels reach it through KernelServices::rays(), hosts give it
// through ShadingHost::rays(); both return nullptr when there is no ray
// tracer, and the kernels then answer the documented defaults
// (docs/rays.md): no hit, zero occlusion, black, full transmission, level 0,
// with one warning. All positions and directions are in "current" (camera)
// space. render/rays/ holds a reference implementation over Embree.
#pragma once

#include "typedesc.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sheen {

// The distance a missed ray reports (BMRT's convention, which shaders
// compare against, as the course notes' occlusion.sl does).
constexpr float kRayMiss = 1e30f;

// What a ray is for, as rayinfo("type") names it.
enum class RayType : uint8_t { Camera, Specular, Diffuse, Transmission };
const char* ray_type_name(RayType);

enum class HitSides : uint8_t { Both, Front, Back };

// The options a shader passes to a ray query as "name", value pairs
// (uniform values; a varying one is reported and its first point used).
struct RayOptions {
    int samples = 1;             // rays per point, where the query samples
    float maxdist = kRayMiss;    // "maxdist": hits farther than this miss
    float bias = -1;             // "bias": ray origins move this far along the ray; < 0: the host's default
    HitSides hitsides = HitSides::Both;  // "hitsides": "front", "back" or "both"
    // "coneangle" (radians): occlusion and indirectdiffuse sample this
    // half-angle around N (default PI/2, the hemisphere); transmission,
    // with samples > 1, a cone around its segment (default 0: the segment
    // alone). trace takes one ray, whatever the options.
    float coneangle = -1;        // < 0: the query's default
    std::string label;           // "label": what rayinfo("label") gives the shaded hits
    std::string subset;          // "subset": only objects of this trace group ("" = all)
};

// Rays as structure of arrays: ray r starts at origin[.][r] and goes along
// direction[.][r] (any length; the host normalizes). `point` says which grid
// point a ray belongs to.
struct RayBatch {
    int count = 0;
    std::vector<int> point;
    std::array<std::vector<float>, 3> origin, direction;
    void resize(int n);
    void set(int r, int pt, const float o[3], const float d[3]);
};

// Per ray: the distance to the nearest hit along the normalized direction
// (kRayMiss on a miss), the hit position and the normal there (facing the
// ray's origin), and the values asked for of the hit point's shader.
struct RayHits {
    std::vector<float> distance;
    std::array<std::vector<float>, 3> P, N;
    void resize(int n);
    bool hit(int r) const { return distance[size_t(r)] < kRayMiss; }
};

// A value trace and gather ask of the shader of the surface hit: a global
// ("Ci", "Oi", "P", "N") or an output parameter of that shader, by name.
// The host fills `values` (component planes over the batch's rays, `comps`
// per element); a miss, or a shader without that variable, leaves zeros.
struct RayOutput {
    std::string name;
    TypeDesc type;
    int comps = 0;
    std::vector<float> values;
    std::vector<uint8_t> found;  // per ray: 1 when the hit's shader has the variable
};

// The state of the rays whose hit points the current grid shades, per point
// (a host shading trace hits runs the hit surface's shader on a batch whose
// points are those hits). Camera rays have depth 0.
struct RayStates {
    std::vector<int> depth;
    std::vector<RayType> type;
    std::array<std::vector<float>, 3> origin, direction;
    std::vector<float> length;
    std::vector<std::string> label;
};

struct KernelContext;
class RayHost;
// "samples", "maxdist", "bias", "coneangle", "label", "subset", "hitsides".
bool is_ray_option(const std::string& name);
// The options of a call, from its operand `first` on ("name", value pairs);
// unknown names and values of the wrong type are warned about and ignored.
RayOptions ray_options(KernelContext& ctx, int first);
// The host's ray tracer, or nullptr after warning (once per process) that
// the ray queries answer their defaults.
RayHost* ray_host_or_warn(KernelContext& ctx);
// environment("raytrace" or "reflection", R, params...), PRMan's ray-traced
// environment: answers it (true) from `samples` rays in the cone of half-angle
// "blur" radians around R from P: a color lookup gives the mean colour the
// rays see, a float one the fraction that hit something. False for any other map.
bool traced_environment(KernelContext& ctx);

class RayHost {
public:
    virtual ~RayHost() = default;

    // The nearest hit of each ray (rayhittest, trace's distance, visibility).
    virtual void intersect(const RayBatch& rays, const RayOptions&, RayHits& hits) = 0;
    // What each ray sees: the hit point shaded with its surface's own shader
    // (trace, gather's "surface:" outputs), to the host's recursion depth;
    // `outputs` name what to return (trace asks for "Ci"). The shaded hits
    // see a ray state of the given type, one deeper than their point's.
    virtual void shade(const RayBatch& rays, const RayOptions&, RayType type, std::vector<RayOutput>& outputs,
                       RayHits& hits) = 0;
    // `samples` directions per axis within `angle` radians of it (gather's
    // cone; uniformly over the cone's solid angle): ray s of axis a is
    // out[a * samples + s], from the axis's origin.
    virtual void cone_rays(const RayBatch& axes, float angle, int samples, RayBatch& out) = 0;
    // Per ray of `at` (origin P, direction N): the fraction of the cone
    // (options.coneangle, default the hemisphere) around N occluded within
    // maxdist, cosine-weighted, from options.samples rays.
    virtual void occlusion(const RayBatch& at, const RayOptions&, std::vector<float>& occluded) = 0;
    // The light arriving at P over the same cone, cosine-weighted: the
    // shaded colour of what each sample ray hits (black on a miss).
    virtual void indirectdiffuse(const RayBatch& at, const RayOptions&, std::array<std::vector<float>, 3>& rgb) = 0;
    // The light transmitted from origin to origin + direction (Psrc to
    // Pdst): 1 unoccluded, 0 blocked (opaque surfaces; a host with
    // translucency returns the product of opacities). With samples > 1 and
    // a coneangle, the mean over that many rays in the cone around the
    // segment, each as long as it (soft shadows).
    virtual void transmission(const RayBatch& segments, const RayOptions&, std::array<std::vector<float>, 3>& rgb) = 0;
    // The rays whose hits the grid being shaded holds, or nullptr (camera rays).
    virtual const RayStates* shading_rays() const { return nullptr; }
};

}  // namespace sheen
