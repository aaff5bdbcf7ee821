#include <stdexcept>

#include "common/classify/kernel.h"
#include "common/classify/plan.h"

namespace volpaint {

namespace detail {

Kernel resolve_kernel(Kernel k) {
    const bool has512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
    if (k == Kernel::Best) return has512 ? Kernel::Avx512 : Kernel::Avx2;
    if (k == Kernel::Avx512 && !has512)
        throw std::invalid_argument("classify: this CPU has no AVX-512");
    return k;
}

void evaluate_run(const Plan& plan, std::span<const float* const> inputs,
                  const std::vector<float>& b1, std::int64_t count, float* out, Kernel kernel) {
    const int weighted = plan.weighted_inputs();
    const RowKernelArgs args{inputs.data(),
                             weighted,
                             plan.unit_tables == 0 ? nullptr : inputs.data() + weighted,
                             plan.hidden_padded,
                             plan.w1t.data(),
                             b1.data(),
                             plan.w2.data(),
                             plan.b2,
                             static_cast<int>(count),
                             out};
    if (kernel == Kernel::Avx512)
        detail::evaluate_row_avx512(args);
    else
        detail::evaluate_row_avx2(args);
}

}  // namespace detail

std::string best_kernel_name() {
    return detail::resolve_kernel(Kernel::Best) == Kernel::Avx512 ? "avx512" : "avx2";
}

}  // namespace volpaint
