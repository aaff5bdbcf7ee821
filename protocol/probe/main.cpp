// volpaint-probe HOST:PORT [--token T | --token-file PATH] [--timeout SECONDS] [--fetch-volume]
// [--fetch-coarsest] [--name NAME] Connects like a renderer and prints the scene JSON and the
// newest weights (and, asked, the coarsest level read brick by brick); for checking that a
// trainer is reachable from another machine. Exit status: 0 with scene and weights,
// 1 when it gave up (the reason is printed), 2 for bad arguments.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/base/cli.h"
#include "common/volume/volume_hash.h"
#include "protocol/client.h"
#include "protocol/remote_source.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"

namespace {

using namespace volpaint;
using namespace volpaint::protocol;

struct ProbeArgs {
    ClientOptions client;
    double timeout_s = 5;
    bool fetch_volume = false;
    bool fetch_coarsest = false;
};

// Returns nothing when --help was printed.
std::optional<ProbeArgs> parse(int argc, char** argv) {
    cli::Program cli("volpaint-probe",
                     "Connects like a renderer and prints the scene JSON and the newest weights.");
    ProbeArgs a;
    a.client.name = "volpaint-probe";
    std::string server;
    TokenFlags token;
    TlsFlags tls;
    cli.app()
        .add_option("HOST:PORT", server,
                    "the trainer (volpaint-trainer --serve --listen HOST:PORT)")
        ->type_name("");
    cli.group("Connection");
    declare_token_options(cli, token, "the trainer's access");
    declare_client_tls_options(cli, tls);
    cli::value(cli, "timeout", a.timeout_s, "SECONDS", "give up after this long")
        ->check(cli::at_least(0));
    cli::value(cli, "name", a.client.name, "NAME", "the name the trainer logs for this client");
    cli::flag(cli, "fetch-volume", a.fetch_volume, "also fetch the volume and check its hash");
    cli::flag(cli, "fetch-coarsest", a.fetch_coarsest,
              "also read the coarsest level brick by brick (hash-checked) and say what it cost");
    if (!cli.parse(argc, argv)) return std::nullopt;
    if (server.empty()) throw std::invalid_argument("no HOST:PORT (see --help)");
    a.client.server = parse_host_port(server);
    a.client.token = resolve_token(token).value_or("");
    a.client.tls = resolve_client_tls(tls, a.client.server);
    return a;
}

// The probe's progress on stderr, each reason said once: a trainer that refuses every reconnect
// (the client retries with back-off) gives one line with the reason and a count, not a screenful.
class StatusLines {
  public:
    explicit StatusLines(std::ostream& out) : out_(out) {}

    void show(ClientState state, const std::string& error, const std::string& peer) {
        if (shown_ && state == *shown_) return;
        shown_ = state;
        if (!error.empty() && error == said_) {
            ++repeats_;
            return;
        }
        out_ << "probe: " << to_string(state) << (peer.empty() ? "" : " to " + peer)
             << (error.empty() ? "" : " (" + error + ")") << "\n";
        if (!error.empty()) said_ = error;
    }

    void give_up(double seconds, const std::string& reason) {
        out_ << "probe: gave up after " << seconds << " s: ";
        if (reason == said_)
            out_ << "the reason above";
        else
            out_ << reason;
        if (repeats_ > 0) out_ << " (the same reason " << repeats_ + 1 << " times)";
        out_ << "\n";
    }

  private:
    std::ostream& out_;
    std::optional<ClientState> shown_;
    std::string said_;  // the last reason printed
    int repeats_ = 0;   // state changes that only repeated it
};

nlohmann::json weights_json(const WeightSet& w) {
    return {{"material_id", w.material_id},
            {"version", w.version},
            {"shape", {w.inputs, w.hidden, 1}},
            {"w1", w.w1},
            {"b1", w.b1},
            {"w2", w.w2},
            {"b2", w.b2}};
}

// The coarsest level through a RemoteSource of its own: what a bricked renderer needs first.
nlohmann::json coarsest_level(const ProbeArgs& args) {
    auto options = args.client;
    options.name += "-bricks";
    const auto timeout = std::chrono::milliseconds(std::int64_t(args.timeout_s * 1000));
    const auto source = RemoteSource::open(options, timeout, timeout);
    const int level = int(source->layout().levels.size()) - 1;
    const Dims& d = source->layout().levels[level].dims;
    std::vector<std::byte> voxels(std::size_t(d.count()) * voxel_bytes(source->layout()));
    source->read(level, {{0, 0, 0}, {d.x, d.y, d.z}}, voxels);
    const auto stats = source->stats();
    return {{"source", format_volume_hash(source->description().id)},
            {"type", to_string(source->layout().type)},
            {"levels", source->layout().levels.size()},
            {"coarsest_level", {{"level", level}, {"dims", {d.x, d.y, d.z}}}},
            {"bricks", stats.bricks_received},
            {"bytes_received", stats.bytes_received},
            {"voxel_bytes", stats.voxel_bytes},
            {"hash_failures", stats.hash_failures}};
}

}  // namespace

int main(int argc, char** argv) {
    std::optional<ProbeArgs> parsed;
    try {
        parsed = parse(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "volpaint-probe: " << e.what() << "\n";
        return 2;
    }
    if (!parsed) return 0;
    const ProbeArgs& args = *parsed;
    Client client(args.client);
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(args.timeout_s);
    StatusLines status(std::cerr);
    status.show(client.state(), "", args.client.server.to_string());
    bool asked_volume = false;
    while (std::chrono::steady_clock::now() < deadline) {
        client.poll();
        status.show(client.state(), client.last_error(), "");
        if (args.fetch_volume && client.scene() && !asked_volume) {
            client.fetch_volume();
            asked_volume = true;
        }
        const bool volume_settled =
            !args.fetch_volume ||
            (asked_volume && client.volume_progress().state != FetchState::Fetching);
        if (client.scene() && !client.weights().empty() && volume_settled) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (!client.scene() || client.weights().empty()) {
        status.give_up(args.timeout_s, client.last_error().empty()
                                           ? std::string(client.scene() ? "no weights published yet"
                                                                        : "no scene received")
                                           : client.last_error());
        if (client.scene()) std::cout << nlohmann::json(*client.scene()).dump(2) << "\n";
        return 1;
    }
    nlohmann::json out{{"server", client.server_name()},
                       {"scene", *client.scene()},
                       {"weights_generation", client.weights_generation()},
                       {"materials_with_weights", client.weights().size()}};
    if (args.fetch_volume) {
        const auto& p = client.volume_progress();
        out["volume_fetch"] = {{"state", to_string(p.state)},
                               {"received", p.received},
                               {"total", p.total},
                               {"error", p.error}};
        if (auto v = client.fetched_volume())
            out["volume_fetch"]["hash"] = format_volume_hash(volume_hash(*v));
    }
    bool bricks_failed = false;
    if (args.fetch_coarsest) try {
            out["bricks"] = coarsest_level(args);
        } catch (const std::exception& e) {
            out["bricks"] = {{"error", e.what()}};
            bricks_failed = true;
        }
    std::cout << out.dump(2) << "\n";
    // One compact line per material: readable next to the scene, easy to diff between machines.
    for (const auto& w : client.weights()) std::cout << weights_json(w).dump() << "\n";
    return bricks_failed ||
                   (args.fetch_volume && client.volume_progress().state != FetchState::Done)
               ? 1
               : 0;
}
