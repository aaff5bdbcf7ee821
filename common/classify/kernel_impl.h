#pragma once
// The row kernel, written once over a SIMD traits type S and instantiated by classify_avx2.cpp
// and classify_avx512.cpp, each compiled for its ISA. Everything here has internal linkage so
// the two instantiations never merge at link time.
#include "common/classify/kernel.h"

namespace volpaint::detail {
namespace {

// 1 / (1 + 2^t) for t = -a log2(e) (folded into the weights): t = n + r with n = floor(t) and
// r in [0, 1], 2^r by its degree-4 minimax polynomial (relative error below 2.6e-6), 2^n by
// S::scale. t is capped at 100 first, so 1 + 2^t stays finite and the sigmoid is 1e-30 rather
// than the NaN a reciprocal of inf gives; a t of -inf gives 2^t = 0 and the sigmoid 1. The cap
// passes a NaN t through, so a NaN input stays NaN.
template <class S>
inline typename S::V sigmoid_of_t(typename S::V t_raw) {
    using V = typename S::V;
    const V t = S::cap_exponent(S::set1(100.0f), t_raw);
    const V r = S::fraction(t);
    V p = S::set1(1.3534167911694569e-2f);
    p = S::fmadd(p, r, S::set1(5.2011460619055400e-2f));
    p = S::fmadd(p, r, S::set1(2.4144275688618990e-1f));
    p = S::fmadd(p, r, S::set1(6.9300383447106400e-1f));
    p = S::fmadd(p, r, S::set1(1.0000025933706653f));
    return S::reciprocal(S::add(S::scale(p, t), S::set1(1.0f)));
}

// The row pointers are copied out of the arguments first: stores through out could otherwise
// alias them, and the compiler would reload all six every vector.
template <class S>
inline bool gradient_row(const GradientArgs& g) {
    using V = typename S::V;
    const float *centre = g.centre, *y_plus = g.y_plus, *y_minus = g.y_minus;
    const float *z_plus = g.z_plus, *z_minus = g.z_minus;
    float* out = g.out;
    const int count = g.count;
    const V hx = S::set1(g.half_inv_x), hy = S::set1(g.half_inv_y), hz = S::set1(g.half_inv_z);
    V largest = S::set1(0.0f);
    for (int x = 0; x < count; x += S::kWidth) {
        const int n = count - x;
        const V gx = S::mul(S::sub(S::load(centre + x + 1, n), S::load(centre + x - 1, n)), hx);
        const V gy = S::mul(S::sub(S::load(y_plus + x, n), S::load(y_minus + x, n)), hy);
        const V gz = S::mul(S::sub(S::load(z_plus + x, n), S::load(z_minus + x, n)), hz);
        const V sq = S::fmadd(gx, gx, S::fmadd(gy, gy, S::mul(gz, gz)));
        largest = S::max(largest, sq);
        S::store(out + x, S::sqrt(sq), n);
    }
    return S::horizontal_max(largest) < 1e36f;
}

// B hidden units over C vectors of voxels: each weight broadcast feeds C FMAs, and B * C
// independent chains hide the FMA and sigmoid latencies. The run tables start the accumulators.
template <class S, int B, int C>
inline void hidden_block(const RowKernelArgs& k, int h0, int x, int n, typename S::V* out) {
    using V = typename S::V;
    V acc[C][B];
    for (int b = 0; b < B; ++b) {
        const V bias = S::set1(k.b1[h0 + b]);
        for (int c = 0; c < C; ++c)
            acc[c][b] = k.run_tables == nullptr
                            ? bias
                            : S::add(bias, S::load(k.run_tables[h0 + b] + x + c * S::kWidth,
                                                   n - c * S::kWidth));
    }
    const int inputs = k.input_count, stride = k.hidden_padded;
    const float* w = k.w1t + h0;
    for (int i = 0; i < inputs; ++i, w += stride) {
        const float* in = k.inputs[i] + x;
        V f[C];
        for (int c = 0; c < C; ++c) f[c] = S::load(in + c * S::kWidth, n - c * S::kWidth);
        for (int b = 0; b < B; ++b) {
            const V wb = S::set1(w[b]);
            for (int c = 0; c < C; ++c) acc[c][b] = S::fmadd(wb, f[c], acc[c][b]);
        }
    }
    for (int b = 0; b < B; ++b) {
        const V w2 = S::set1(k.w2[h0 + b]);
        for (int c = 0; c < C; ++c) out[c] = S::fmadd(w2, sigmoid_of_t<S>(acc[c][b]), out[c]);
    }
}

template <class S, int C>
inline void evaluate_vectors(const RowKernelArgs& k, int x, int n) {
    typename S::V out[C];
    for (int c = 0; c < C; ++c) out[c] = S::set1(k.b2);
    int h = 0;
    for (; h + 8 <= k.hidden_padded; h += 8) hidden_block<S, 8, C>(k, h, x, n, out);
    for (; h < k.hidden_padded; h += 4) hidden_block<S, 4, C>(k, h, x, n, out);
    for (int c = 0; c < C; ++c)
        S::store(k.out + x + c * S::kWidth, sigmoid_of_t<S>(out[c]), n - c * S::kWidth);
}

template <class S>
inline void evaluate_row(const RowKernelArgs& k) {
    constexpr int kPair = 2 * S::kWidth;
    int x = 0;
    for (; x + kPair <= k.count; x += kPair) evaluate_vectors<S, 2>(k, x, kPair);
    for (; x < k.count; x += S::kWidth) evaluate_vectors<S, 1>(k, x, k.count - x);
}

}  // namespace
}  // namespace volpaint::detail
