#include "common/learning/sample_set.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace volpaint {

void SampleSet::add(std::span<const float> raw, bool material, std::int32_t group) {
    if (raw.size() != static_cast<std::size_t>(inputs))
        throw std::invalid_argument("sample set: row has " + std::to_string(raw.size()) +
                                    " features, the set " + std::to_string(inputs));
    features.insert(features.end(), raw.begin(), raw.end());
    labels.push_back(material ? 1 : 0);
    groups.push_back(group);
}

std::size_t SampleSet::material_count() const {
    return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), 1));
}

}  // namespace volpaint
