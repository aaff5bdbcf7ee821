// AVX2 + FMA row kernel (the baseline ISA), for CPUs without AVX-512.
#include <immintrin.h>

#include "common/classify/kernel_impl.h"

namespace volpaint::detail {
namespace {

struct Avx2 {
    using V = __m256;
    static constexpr int kWidth = 8;
    static __m256i mask(int n) {
        return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    }
    static V load(const float* p, int n) {
        return n >= kWidth ? _mm256_loadu_ps(p) : _mm256_maskload_ps(p, mask(n));
    }
    static void store(float* p, V v, int n) {
        if (n >= kWidth)
            _mm256_storeu_ps(p, v);
        else
            _mm256_maskstore_ps(p, mask(n), v);
    }
    static V max(V a, V b) { return _mm256_max_ps(a, b); }
    static V sqrt(V a) { return _mm256_sqrt_ps(a); }
    static float horizontal_max(V a) {
        alignas(32) float lanes[kWidth];
        _mm256_store_ps(lanes, a);
        float m = lanes[0];
        for (float v : lanes) m = v > m ? v : m;
        return m;
    }
    static V set1(float v) { return _mm256_set1_ps(v); }
    static V add(V a, V b) { return _mm256_add_ps(a, b); }
    static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
    static V fmadd(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
    static V floor(V a) { return _mm256_round_ps(a, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
    // t held at most bound and, for the exponent trick in scale (floor(t) in [-126, 127]), at
    // least -126; max/min return their second operand when either is NaN, so a NaN t stays NaN.
    static V cap_exponent(V bound, V t) {
        return _mm256_max_ps(_mm256_set1_ps(-126.0f), _mm256_min_ps(bound, t));
    }
    static V fraction(V t) { return _mm256_sub_ps(t, floor(t)); }
    static V scale(V p, V t) {
        const __m256i e = _mm256_add_epi32(_mm256_cvtps_epi32(floor(t)), _mm256_set1_epi32(127));
        return _mm256_mul_ps(p, _mm256_castsi256_ps(_mm256_slli_epi32(e, 23)));
    }
    static V reciprocal(V d) {  // rcp (12 bits) and one Newton step: about 2e-7 relative
        const V r = _mm256_rcp_ps(d);
        return _mm256_mul_ps(r, _mm256_fnmadd_ps(d, r, _mm256_set1_ps(2.0f)));
    }
};

}  // namespace

void evaluate_row_avx2(const RowKernelArgs& args) {
    evaluate_row<Avx2>(args);
}

bool gradient_row_avx2(const GradientArgs& args) {
    return gradient_row<Avx2>(args);
}

}  // namespace volpaint::detail
