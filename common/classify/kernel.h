#pragma once
// The vectorised network evaluation over one row segment, shared by the AVX2 and AVX-512 kernels
// (kernel_avx2.cpp, kernel_avx512.cpp). Inputs arrive as structure-of-arrays: one pointer per
// varying input, element x of the segment at inputs[i][x].
namespace volpaint::detail {

struct RowKernelArgs {
    const float* const* inputs;  // varying inputs, each with a weight per hidden unit
    int input_count;
    // nullptr, or hidden_padded pointers: what the axis-only inputs along the run add to hidden
    // unit h at element x, run_tables[h][x] (already weighted and scaled).
    const float* const* run_tables;
    int hidden_padded;  // a multiple of 4; padded units have zero weights
    const float* w1t;   // input_count x hidden_padded: w1t[i * hidden_padded + h]
    const float* b1;    // hidden_padded, this row's constant inputs folded in
    const float* w2;    // hidden_padded
    float b2;
    int count;   // voxels in the segment
    float* out;  // count probabilities
};

// Every weight and bias arrives multiplied by -log2(e), so an accumulator holds t = -a log2(e)
// and the sigmoid is 1 / (1 + 2^t) without a multiply.
void evaluate_row_avx2(const RowKernelArgs& args);
void evaluate_row_avx512(const RowKernelArgs& args);

// Gradient magnitude along a row segment from the centre row (read at x - 1 and x + 1) and the
// +y, -y, +z, -z rows. Returns false when a squared component sum reached 1e36 (float overflow
// is near): the caller recomputes that row in double.
struct GradientArgs {
    const float *centre, *y_plus, *y_minus, *z_plus, *z_minus;
    float half_inv_x, half_inv_y, half_inv_z;  // 0.5 / spacing
    int count;
    float* out;
};
bool gradient_row_avx2(const GradientArgs& args);
bool gradient_row_avx512(const GradientArgs& args);

}  // namespace volpaint::detail
