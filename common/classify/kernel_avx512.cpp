// AVX-512 row kernel; this file alone is compiled with AVX-512 flags (see CMakeLists.txt).
// GCC 12 warns falsely inside its own avx512fintrin.h (_mm512_undefined_ps as the pass-through
// operand of unmasked intrinsics, GCC bug 105593).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>

#include "common/classify/kernel_impl.h"

namespace volpaint::detail {
namespace {

struct Avx512 {
    using V = __m512;
    static constexpr int kWidth = 16;
    static __mmask16 mask(int n) { return static_cast<__mmask16>((1u << n) - 1u); }  // n < 16
    static V load(const float* p, int n) {
        return n >= kWidth ? _mm512_loadu_ps(p) : _mm512_maskz_loadu_ps(mask(n), p);
    }
    static void store(float* p, V v, int n) {
        if (n >= kWidth)
            _mm512_storeu_ps(p, v);
        else
            _mm512_mask_storeu_ps(p, mask(n), v);
    }
    static V max(V a, V b) { return _mm512_max_ps(a, b); }
    static V sqrt(V a) { return _mm512_sqrt_ps(a); }
    static float horizontal_max(V a) { return _mm512_reduce_max_ps(a); }
    static V set1(float v) { return _mm512_set1_ps(v); }
    static V add(V a, V b) { return _mm512_add_ps(a, b); }
    static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
    static V fmadd(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
    // t held at most bound (scalef needs no lower one); min returns its second operand when
    // either is NaN, so a NaN t stays NaN.
    static V cap_exponent(V bound, V t) { return _mm512_min_ps(bound, t); }
    // t - floor(t) in one instruction (vreduceps), 1 for tiny negative t (then floor(t) = -1).
    static V fraction(V t) {
        return _mm512_reduce_ps(t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    }
    // p 2^floor(t): scalef floors its exponent operand itself and takes any (-inf gives 0).
    static V scale(V p, V t) { return _mm512_scalef_ps(p, t); }
    static V reciprocal(V d) {  // rcp14 and one Newton step: about 1e-7 relative error
        const V r = _mm512_rcp14_ps(d);
        return _mm512_mul_ps(r, _mm512_fnmadd_ps(d, r, _mm512_set1_ps(2.0f)));
    }
};

}  // namespace

void evaluate_row_avx512(const RowKernelArgs& args) {
    evaluate_row<Avx512>(args);
}

bool gradient_row_avx512(const GradientArgs& args) {
    return gradient_row<Avx512>(args);
}

}  // namespace volpaint::detail
