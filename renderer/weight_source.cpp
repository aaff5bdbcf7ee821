#include "renderer/weight_source.h"

#include "common/session/weight_set_io.h"

namespace volpaint {

FileWeightSource::FileWeightSource(const std::string& path)
    : path_(path), weight_sets_(load_weights_json(path).weight_sets) {}

}  // namespace volpaint
