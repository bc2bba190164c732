// The answers of a renderer without photon maps, area shadow maps, bump
// maps, subsurface point clouds, Ptex maps or point-based global
// illumination (builtins_later.cpp): black, nothing in shadow, no
// displacement, no scattered light, 0, no indirect light and nothing baked;
// each call site warns once, so a shader that relies on the feature says so
// when it runs (docs/dialect.md, class 1).
#include "kernel_table.h"

#include <fmt/format.h>

namespace sheen {

namespace {

template <const char* Name, const char* What>
void no_such_map(KernelContext& ctx) {
    ctx.warning(fmt::format("{}(): this host has {}, so it gives 0", Name, What));
    const Arg& r = ctx.arg(0);
    for_result_points(ctx, r, [&](int i) {
        for (int c = 0; c < r.comps; ++c) r.at(c, i) = 0.f;
    });
}

constexpr char kPhotons[] = "no photon maps", kAreaShadows[] = "no area shadow maps", kBumps[] = "no bump maps",
               kScattering[] = "no subsurface scattering", kPtex[] = "no Ptex maps",
               kPointBased[] = "no point-based global illumination (a research fork of Aqsis's)";
constexpr char kPhotonmap[] = "photonmap", kCaustic[] = "caustic", kAreashadow[] = "areashadow", kBump[] = "bump",
               kSubsurface[] = "subsurface", kPtexture[] = "ptexture", kIndirect[] = "indirect",
               kBakeBrdf[] = "bake3d_brdf", kBakeDiffuse[] = "bake3d_diffuse", kBakeNondiffuse[] = "bake3d_nondiffuse";

}  // namespace

void register_later_kernels(KernelTable& t) {
    t.add("photonmap", "csq*", no_such_map<kPhotonmap, kPhotons>);
    t.add("caustic", "cqq", no_such_map<kCaustic, kPhotons>);
    t.add("areashadow", "fsq*", no_such_map<kAreashadow, kAreaShadows>);
    t.add("areashadow", "csq*", no_such_map<kAreashadow, kAreaShadows>);
    t.add("bump", "qsqqq*", no_such_map<kBump, kBumps>);
    t.add("subsurface", "cqq*", no_such_map<kSubsurface, kScattering>);
    t.add("ptexture", "fsff*", no_such_map<kPtexture, kPtex>);
    t.add("ptexture", "csff*", no_such_map<kPtexture, kPtex>);
    t.add("indirect", "cqqqf*", no_such_map<kIndirect, kPointBased>);
    t.add("indirect", "cssqqq*", no_such_map<kIndirect, kPointBased>);
    t.add("bake3d_brdf", "cssqq*", no_such_map<kBakeBrdf, kPointBased>);
    t.add("bake3d_brdf", "csqqq*", no_such_map<kBakeBrdf, kPointBased>);
    t.add("bake3d_diffuse", "csqqcf*", no_such_map<kBakeDiffuse, kPointBased>);
    t.add("bake3d_nondiffuse", "csqqcf*", no_such_map<kBakeNondiffuse, kPointBased>);
}

}  // namespace sheen
