#pragma once
// The vectorised network evaluation over one row segment, shared by the AVX2 and AVX-512 kernels
// (classify_avx2.cpp, classify_avx512.cpp). Inputs arrive as structure-of-arrays: one pointer per
// varying input, element x of the segment at inputs[i][x].
namespace volpaint::detail {

struct RowKernelArgs {
    const float* const* inputs;  // varying inputs
    int input_count;
    int hidden_padded;  // a multiple of 4; padded units have zero weights
    const float* w1t;   // input_count x hidden_padded: w1t[i * hidden_padded + h]
    const float* b1;    // hidden_padded, this row's constant inputs folded in
    const float* w2;    // hidden_padded
    float b2;
    int count;   // voxels in the segment
    float* out;  // count probabilities
};

void evaluate_row_avx2(const RowKernelArgs& args);
void evaluate_row_avx512(const RowKernelArgs& args);

}  // namespace volpaint::detail
