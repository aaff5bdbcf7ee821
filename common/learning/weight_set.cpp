#include "common/learning/weight_set.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "common/base/byte_order.h"
#include "common/base/json_field.h"

namespace volpaint {

namespace {
bool all_finite(const std::vector<float>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

std::string who(const WeightSet& w) {
    return "weight set of material " + std::to_string(w.material_id);
}

std::string shape_text(int inputs, int hidden) {
    return std::to_string(inputs) + "-" + std::to_string(hidden) + "-1";
}

void check_shape_bounds(const WeightSet& w) {
    if (w.inputs < 1 || w.inputs > kMaxWeightSetInputs || w.hidden < 1 ||
        w.hidden > kMaxWeightSetHidden)
        throw std::invalid_argument(who(w) + ": shape " + shape_text(w.inputs, w.hidden) +
                                    " outside 1.." + std::to_string(kMaxWeightSetInputs) +
                                    " inputs and 1.." + std::to_string(kMaxWeightSetHidden) +
                                    " hidden units");
}

constexpr std::size_t kBoxFloats = 6;

std::size_t float_count(int inputs, int hidden, WeightRecordLayout layout) {
    return std::size_t(hidden) * std::size_t(inputs + 2) + 1 +
           (layout == WeightRecordLayout::WithBox ? kBoxFloats : 0);
}

// Little-endian whatever the host, so files and frames move between machines.
template <typename T>
void put(std::uint8_t*& p, T value) {
    store_value<T>(p, value, host_is_big_endian());
    p += sizeof(T);
}

template <typename T>
T get(const std::uint8_t*& p) {
    const T value = load_value<T>(p, host_is_big_endian());
    p += sizeof(T);
    return value;
}

void put_floats(std::uint8_t*& p, const std::vector<float>& v) {
    for (float x : v) put(p, x);
}

void get_floats(const std::uint8_t*& p, std::vector<float>& v, std::size_t n) {
    v.resize(n);
    for (float& x : v) x = get<float>(p);
}
}  // namespace

void WeightSet::validate() const {
    check_shape_bounds(*this);
    if (!shape_ok())
        throw std::invalid_argument(who(*this) + ": array sizes do not fit its shape " +
                                    shape_text(inputs, hidden));
    if (!all_finite(w1) || !all_finite(b1) || !all_finite(w2) || !std::isfinite(b2))
        throw std::invalid_argument(who(*this) + ": a weight is NaN or infinite");
    if (!box.valid())
        throw std::invalid_argument(who(*this) +
                                    ": position box not within 0 <= lo <= hi <= 1 on every axis");
}

void to_json(nlohmann::json& j, const WeightSet& w) {
    j = nlohmann::json{{"material_id", w.material_id},
                       {"version", w.version},
                       {"inputs", w.inputs},
                       {"hidden", w.hidden},
                       {"w1", w.w1},
                       {"b1", w.b1},
                       {"w2", w.w2},
                       {"b2", w.b2},
                       {"position_box", {{"lo", w.box.lo}, {"hi", w.box.hi}}}};
}

void from_json(const nlohmann::json& j, WeightSet& w) {
    WeightSet s;
    s.material_id = json_field<std::uint32_t>(j, "material_id");
    s.version = json_field<std::uint64_t>(j, "version");
    s.inputs = json_field<int>(j, "inputs");
    s.hidden = json_field<int>(j, "hidden");
    s.w1 = json_field<std::vector<float>>(j, "w1");
    s.b1 = json_field<std::vector<float>>(j, "b1");
    s.w2 = json_field<std::vector<float>>(j, "w2");
    s.b2 = json_field<float>(j, "b2");
    if (j.contains("position_box"))
        json_section("field 'position_box'", [&] {
            const auto& b = j.at("position_box");
            s.box.lo = json_field<std::array<float, 3>>(b, "lo");
            s.box.hi = json_field<std::array<float, 3>>(b, "hi");
        });
    s.validate();
    w = std::move(s);
}

std::size_t weight_set_record_bytes(const WeightSet& w) {
    return kWeightSetRecordHeaderBytes +
           sizeof(float) * (w.w1.size() + w.b1.size() + w.w2.size() + 1 + kBoxFloats);
}

void encode_weight_set(const WeightSet& w, std::vector<std::uint8_t>& out) {
    w.validate();
    const std::size_t at = out.size();
    out.resize(at + weight_set_record_bytes(w));
    std::uint8_t* p = out.data() + at;
    put(p, w.material_id);
    put(p, w.version);
    put(p, static_cast<std::uint16_t>(w.inputs));
    put(p, static_cast<std::uint16_t>(w.hidden));
    put_floats(p, w.w1);
    put_floats(p, w.b1);
    put_floats(p, w.w2);
    put(p, w.b2);
    for (float x : w.box.lo) put(p, x);
    for (float x : w.box.hi) put(p, x);
}

WeightSet decode_weight_set(std::span<const std::uint8_t>& bytes, WeightRecordLayout layout) {
    if (bytes.size() < kWeightSetRecordHeaderBytes)
        throw std::invalid_argument("weight set record cut short: " + std::to_string(bytes.size()) +
                                    " of its " + std::to_string(kWeightSetRecordHeaderBytes) +
                                    " header bytes");
    const std::uint8_t* p = bytes.data();
    WeightSet w;
    w.material_id = get<std::uint32_t>(p);
    w.version = get<std::uint64_t>(p);
    w.inputs = get<std::uint16_t>(p);
    w.hidden = get<std::uint16_t>(p);
    check_shape_bounds(w);
    const std::size_t need = sizeof(float) * float_count(w.inputs, w.hidden, layout);
    if (need > bytes.size() - kWeightSetRecordHeaderBytes)  // before allocating
        throw std::invalid_argument(who(w) + ": claims more weights than the bytes hold");
    get_floats(p, w.w1, std::size_t(w.inputs) * w.hidden);
    get_floats(p, w.b1, std::size_t(w.hidden));
    get_floats(p, w.w2, std::size_t(w.hidden));
    w.b2 = get<float>(p);
    if (layout == WeightRecordLayout::WithBox) {
        for (float& x : w.box.lo) x = get<float>(p);
        for (float& x : w.box.hi) x = get<float>(p);
    }
    w.validate();
    bytes = bytes.subspan(kWeightSetRecordHeaderBytes + need);
    return w;
}

}  // namespace volpaint
