#pragma once
// The row kernel, written once over a SIMD traits type S and instantiated by classify_avx2.cpp
// and classify_avx512.cpp, each compiled for its ISA. Everything here has internal linkage so
// the two instantiations never merge at link time.
#include "common/classify_kernel.h"

namespace volpaint::detail {
namespace {

// e^x for x in [-87.3, 88] (Cephes expf: range reduction by ln 2, degree-6 polynomial, about
// 1e-7 relative error), then 1 / (1 + e^-a).
template <class S>
inline typename S::V sigmoid(typename S::V a) {
    using V = typename S::V;
    const V x = S::min(S::max(S::sub(S::set1(0.0f), a), S::set1(-87.3f)), S::set1(88.0f));
    const V n = S::round(S::mul(x, S::set1(1.44269504088896341f)));
    V r = S::fmadd(n, S::set1(-0.693359375f), x);
    r = S::fmadd(n, S::set1(2.12194440e-4f), r);
    V p = S::set1(1.9875691500e-4f);
    p = S::fmadd(p, r, S::set1(1.3981999507e-3f));
    p = S::fmadd(p, r, S::set1(8.3334519073e-3f));
    p = S::fmadd(p, r, S::set1(4.1665795894e-2f));
    p = S::fmadd(p, r, S::set1(1.6666665459e-1f));
    p = S::fmadd(p, r, S::set1(5.0000001201e-1f));
    p = S::fmadd(S::mul(p, r), r, S::add(r, S::set1(1.0f)));
    const V e = S::mul(p, S::exp2_int(n));
    return S::reciprocal(S::add(e, S::set1(1.0f)));
}

template <class S, int B>
inline void hidden_block(const RowKernelArgs& k, int h0, int x, int n, typename S::V& out) {
    using V = typename S::V;
    V acc[B];
    for (int b = 0; b < B; ++b) acc[b] = S::set1(k.b1[h0 + b]);
    for (int i = 0; i < k.input_count; ++i) {
        const V f = S::load(k.inputs[i] + x, n);
        const float* w = k.w1t + i * k.hidden_padded + h0;
        for (int b = 0; b < B; ++b) acc[b] = S::fmadd(S::set1(w[b]), f, acc[b]);
    }
    for (int b = 0; b < B; ++b) out = S::fmadd(S::set1(k.w2[h0 + b]), sigmoid<S>(acc[b]), out);
}

template <class S>
inline void evaluate_row(const RowKernelArgs& k) {
    for (int x = 0; x < k.count; x += S::kWidth) {
        const int n = k.count - x < S::kWidth ? k.count - x : S::kWidth;
        typename S::V out = S::set1(k.b2);
        int h = 0;
        for (; h + 8 <= k.hidden_padded; h += 8) hidden_block<S, 8>(k, h, x, n, out);
        for (; h < k.hidden_padded; h += 4) hidden_block<S, 4>(k, h, x, n, out);
        S::store(k.out + x, sigmoid<S>(out), n);
    }
}

}  // namespace
}  // namespace volpaint::detail
