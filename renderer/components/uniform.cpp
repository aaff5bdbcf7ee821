#include "renderer/components/uniform.h"

#include <utility>

namespace volpaint {

Uniform::Uniform(std::string type, std::string name, std::string comment)
    : type_(std::move(type)), name_(std::move(name)), comment_(std::move(comment)) {}

std::string Uniform::declaration(const std::string& array_size) const {
    std::string s = "uniform ";
    s.append(type_).append(" ").append(name_);
    if (!array_size.empty()) s.append("[").append(array_size).append("]");
    s.append(";");
    if (!comment_.empty()) s.append("  // ").append(comment_);
    return s.append("\n");
}

std::string indexed(const std::string& base, int index) {
    return std::string(base).append(std::to_string(index));
}

}  // namespace volpaint
