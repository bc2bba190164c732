// Matrix kernels (reference section 7.2): comp, setcomp, determinant and
// the concatenations translate, rotate and scale. transform(matrix, ...) is
// with the geometry kernels.
#include "kernels_geometry.h"
#include "matrix_math.h"

namespace sheen::geometry {

namespace {

using Mat = std::array<float, 16>;

// The matrix operand shape for map_lanes: sixteen planes, one per entry.
struct M16 {
    struct In {
        std::array<const float*, 16> p;
        Mat operator[](int i) const {
            Mat m;
            for (int k = 0; k < 16; ++k) m[size_t(k)] = p[size_t(k)][i];
            return m;
        }
    };
    struct Out {
        std::array<float*, 16> p;
        void set(int i, const Mat& m) const {
            for (int k = 0; k < 16; ++k) p[size_t(k)][i] = m[size_t(k)];
        }
    };
    static In read(Lanes& lanes, const Arg& a) {
        In in;
        for (int k = 0; k < 16; ++k) in.p[size_t(k)] = lanes.in(a, k);
        return in;
    }
    static Out write(Lanes& lanes, Arg& a) {
        Out out;
        for (int k = 0; k < 16; ++k) out.p[size_t(k)] = lanes.out(a, k);
        return out;
    }
};

// The concatenations act before m, in m's own frame, as RiTranslate,
// RiRotate and RiScale act on the current transformation (and as Aqsis's
// shadeops do): transform(translate(m, t), p) == transform(m, p + t).
Mat concatenate(const Mat& first, const Mat& m) {
    Mat r;
    matrix_math::multiply(first.data(), m.data(), r.data());
    return r;
}

Mat identity() {
    Mat m;
    matrix_math::identity(m.data());
    return m;
}

Mat translate(const Mat& m, Vec3 t) {
    Mat tm = identity();
    tm[12] = t.x, tm[13] = t.y, tm[14] = t.z;
    return concatenate(tm, m);
}

Mat scale(const Mat& m, Vec3 s) {
    Mat sm = identity();
    sm[0] = s.x, sm[5] = s.y, sm[10] = s.z;
    return concatenate(sm, m);
}

// A right-handed rotation by `angle` radians about `axis`; its rows are the
// images of the basis vectors, since points are row vectors. A zero axis
// gives the identity.
Mat rotate(const Mat& m, float angle, Vec3 axis) {
    Vec3 u = normalize(axis);
    Mat rm = identity();
    if (dot(u, u) == 0.f) return m;
    float c = std::cos(angle), s = std::sin(angle);
    for (int row = 0; row < 3; ++row) {
        Vec3 e{row == 0 ? 1.f : 0.f, row == 1 ? 1.f : 0.f, row == 2 ? 1.f : 0.f};
        Vec3 r = e * c + cross(u, e) * s + u * (dot(u, e) * (1.f - c));
        rm[size_t(4 * row)] = r.x, rm[size_t(4 * row + 1)] = r.y, rm[size_t(4 * row + 2)] = r.z;
    }
    return concatenate(rm, m);
}

// comp(m, row, column): 0, after an error, where an index is not 0 .. 3.
void matrix_comp(KernelContext& ctx) {
    Lanes lanes(ctx.mask, {&ctx.arg(1), &ctx.arg(2), &ctx.arg(3)});
    M16::In m = M16::read(lanes, ctx.arg(1));
    Indices<2> index(lanes, {&ctx.arg(2), &ctx.arg(3)}, 4);
    float* r = lanes.out(ctx.arg(0), 0);
    for (int i = 0; i < lanes.count(); ++i) {
        int k[2];
        r[i] = index.at(lanes, i, k) ? m.p[size_t(4 * k[0] + k[1])][i] : 0.f;
    }
    index.report(ctx, "comp");
    lanes.commit();
}

// setcomp(m, row, column, value): no write, after an error, where an index is out of range.
void matrix_setcomp(KernelContext& ctx) {
    Arg& m = ctx.arg(0);
    Lanes lanes(ctx.mask, {&m, &ctx.arg(1), &ctx.arg(2), &ctx.arg(3)});
    Indices<2> index(lanes, {&ctx.arg(1), &ctx.arg(2)}, 4);
    const float* value = lanes.in(ctx.arg(3), 0);
    float* planes[16];
    for (int k = 0; k < 16; ++k) planes[k] = lanes.out(m, k, true);
    for (int i = 0; i < lanes.count(); ++i) {
        int k[2];
        if (index.at(lanes, i, k)) planes[4 * k[0] + k[1]][i] = value[i];
    }
    index.report(ctx, "setcomp");
    lanes.commit();
}

}  // namespace

void register_matrix_kernels(KernelTable& t) {
    t.add("comp", "fmff", matrix_comp);
    t.add("setcomp", "mfff", matrix_setcomp);
    t.add("determinant", "fm",
          [](KernelContext& ctx) { map_lanes<F1, M16>(ctx, [](const Mat& m) { return matrix_math::determinant(m.data()); }); });
    t.add("translate", "mmq", [](KernelContext& ctx) { map_lanes<M16, M16, T3>(ctx, translate); });
    t.add("rotate", "mmfq", [](KernelContext& ctx) { map_lanes<M16, M16, F1, T3>(ctx, rotate); });
    t.add("scale", "mmq", [](KernelContext& ctx) { map_lanes<M16, M16, T3>(ctx, scale); });
}

}  // namespace sheen::geometry
