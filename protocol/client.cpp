#include "protocol/client.h"

#include "common/base/enum_names.h"
#include "protocol/client_connection.h"

namespace volpaint::protocol {

namespace {
constexpr EnumName<ClientState> kClientStateNames[] = {
    {ClientState::Connecting, "connecting"},
    {ClientState::Connected, "connected"},
    {ClientState::Stale, "stale"},
    {ClientState::Reconnecting, "reconnecting"},
};
}  // namespace

std::string to_string(ClientState state) {
    return name_of(kClientStateNames, state);
}

Client::Client(ClientOptions options) : owned_io_(std::make_unique<asio::io_context>(1)) {
    connection_ = std::make_shared<ClientConnection>(*owned_io_, std::move(options));
    connection_->start();
}

Client::Client(asio::io_context& io, ClientOptions options)
    : connection_(std::make_shared<ClientConnection>(io, std::move(options))) {
    connection_->start();
}

Client::~Client() {
    connection_.reset();  // before the io_context it may own
}

void Client::poll() {
    connection_->poll();
}
ClientState Client::state() const {
    return connection_->state();
}
const std::string& Client::last_error() const {
    return connection_->last_error();
}
const std::string& Client::server_name() const {
    return connection_->server_name();
}
const ClientCounters& Client::counters() const {
    return connection_->counters();
}
const std::vector<WeightSet>& Client::weights() const {
    return connection_->weights();
}
const WeightSet* Client::weights_for(std::uint32_t material_id) const {
    for (const auto& w : connection_->weights())
        if (w.material_id == material_id) return &w;
    return nullptr;
}
std::uint64_t Client::weights_generation() const {
    return connection_->generation();
}
bool Client::take_weights_changed() {
    return connection_->take_weights_changed();
}
const std::optional<Scene>& Client::scene() const {
    return connection_->scene();
}
std::optional<SceneChange> Client::take_scene_change() {
    return connection_->take_scene_change();
}
void Client::fetch_volume() {
    connection_->fetch_volume();
}
const FetchProgress& Client::volume_progress() const {
    return connection_->volume_fetch().progress();
}
std::shared_ptr<const Volume> Client::fetched_volume() const {
    return connection_->volume_fetch().volume();
}

const SourceDescription* Client::source() const {
    const auto& s = connection_->source();
    return s ? &*s : nullptr;
}

}  // namespace volpaint::protocol
