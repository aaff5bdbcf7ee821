// Protocol figures on loopback: publish-to-poll latency (1 and 64 clients), WEIGHTS frame size,
// how many clients one server takes, volume fetch throughput, and how long a renderer with the
// right token takes to connect while thousands of connections that never send HELLO are held.
// The same over TLS beside the plain figures: connect time, latency, fetch throughput. Bricks:
// bricks/s and MB/s of a RemoteSource over loopback (raw, DEFLATE, TLS), the bytes a renderer
// needs for the coarsest levels of a 512^3 uint16 pyramid against the whole float32 fetch, and
// what DEFLATE saves and costs on the bricks of a real scan (Colin27, when --colin names it).
// Prints `figure NAME VALUE UNIT` lines (scripts/bench_protocol.sh passes them on).
//
// Usage: volpaint-bench-protocol [--publishes N] [--max-clients N] [--fetches N] [--unauth N]
//                                [--bricks-only] [--colin FILE]
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <asio.hpp>

#include "common/base/cli.h"
#include "common/volume/brick_grid.h"
#include "common/volume/volume_io.h"
#include "protocol/brick_codec.h"
#include "protocol/client.h"
#include "protocol/messages.h"
#include "protocol/remote_source.h"
#include "protocol/server.h"
#include "protocol/tls.h"
#include "tests/bench/bench_main.h"
#include "tests/brick_test_source.h"

namespace {

using namespace volpaint;
using namespace volpaint::protocol;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Args {
    int publishes = 10000;
    int max_clients = 16384;
    int fetches = 5;
    int unauth = 4000;
    bool bricks_only = false;
    std::string colin;
};

void declare_args(cli::Program& cl, Args& a) {
    cli::value(cl, "publishes", a.publishes, "N", "weight versions published per latency run")
        ->check(cli::positive());
    cli::value(cl, "max-clients", a.max_clients, "N", "clients tried at most for the maximum")
        ->check(cli::positive());
    cli::value(cl, "fetches", a.fetches, "N", "volume fetches timed")->check(cli::positive());
    cli::value(cl, "unauth", a.unauth, "N", "connections held that never send HELLO")
        ->check(cli::at_least(0));
    cli::flag(cl, "bricks-only", a.bricks_only, "only the brick figures");
    cli::value(cl, "colin", a.colin, "FILE",
               "a real scan (Colin27's ch2.nii.gz) for DEFLATE's figures on bricks");
}

WeightSet network(int inputs, int hidden, std::uint64_t version) {
    WeightSet w;
    w.material_id = 1;
    w.version = version;
    w.inputs = inputs;
    w.hidden = hidden;
    w.w1.assign(std::size_t(inputs) * hidden, 0.25f);
    w.b1.assign(hidden, 0.5f);
    w.w2.assign(hidden, -0.5f);
    w.b2 = float(version);
    return w;
}

// One identity per run, made in a temporary folder (as a trainer's first start would).
struct BenchTls {
    std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                ("volpaint-bench-tls-" + std::to_string(::getpid()));
    TlsIdentity identity = load_or_create_tls_identity(dir);
    ~BenchTls() { std::filesystem::remove_all(dir); }
};

ServerOptions quiet_server(const BenchTls* tls = nullptr) {
    ServerOptions o;
    if (tls) o.tls = tls->identity;
    o.listen = {"127.0.0.1", 0};
    o.max_clients = 1u << 20;
    o.max_handshakes = 1u << 20;  // thousands of clients connect at once from 127.0.0.1
    o.max_handshakes_per_address = 1u << 20;
    o.log = [](const std::string&) {};
    return o;
}

ClientOptions client_for(const Server& server) {
    ClientOptions o;
    o.server = {"127.0.0.1", server.port()};
    o.tls.enabled = !server.tls_fingerprint().empty();
    o.tls.fingerprint = server.tls_fingerprint();
    return o;
}

const char* transport_of(const Server& server) {
    return server.tls_fingerprint().empty() ? "plain TCP" : "TLS";
}

template <typename Done>
bool spin_until(std::vector<Client*>& clients, Done done, std::chrono::milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until) {
        for (Client* c : clients) c->poll();
        if (done()) return true;
        std::this_thread::yield();  // the server thread may need this core
    }
    return false;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

// Each publish, then every client polled in turn (as each renderer would in its frame loop)
// until all hold it; a client's sample is the time from publish() to the poll that saw it.
// With shared_io the clients share one io_context, so one poll reads every socket that is ready
// (as 64 renderers on 64 machines would, in parallel); without it each polls its own in turn.
void bench_latency(int client_count, int publishes, bool shared_io, const char* figure,
                   const BenchTls* tls = nullptr) {
    Server server(quiet_server(tls));
    asio::io_context io(1);
    std::vector<std::unique_ptr<Client>> owned;
    std::vector<Client*> clients;
    for (int i = 0; i < client_count; ++i) {
        owned.push_back(shared_io ? std::make_unique<Client>(io, client_for(server))
                                  : std::make_unique<Client>(client_for(server)));
        clients.push_back(owned.back().get());
    }
    spin_until(
        clients,
        [&] {
            return std::all_of(clients.begin(), clients.end(),
                               [](Client* c) { return c->state() == ClientState::Connected; });
        },
        10s);
    std::vector<double> samples;
    samples.reserve(std::size_t(client_count) * publishes);
    int timeouts = 0;
    for (int i = 1; i <= publishes; ++i) {
        const auto t0 = Clock::now();
        const std::uint64_t gen = server.publish({network(11, 8, std::uint64_t(i))});
        std::vector<bool> seen(clients.size(), false);
        std::size_t left = clients.size();
        while (left > 0 && Clock::now() - t0 < 1s) {
            for (std::size_t c = 0; c < clients.size(); ++c) {
                if (seen[c]) continue;
                clients[c]->poll();
                if (clients[c]->weights_generation() == gen) {
                    seen[c] = true;
                    --left;
                    samples.push_back(
                        std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
                }
            }
            std::this_thread::yield();  // the server thread may need this core
        }
        timeouts += int(left);
    }
    std::printf(
        "latency %s, %d client(s) %s, %d publishes: median %.3f ms, p99 %.3f ms, "
        "max %.3f ms, %d missed (1 s)\n",
        transport_of(server), client_count,
        shared_io ? "sharing one io_context" : "each with its own io_context", publishes,
        percentile(samples, 0.5), percentile(samples, 0.99), percentile(samples, 1.0), timeouts);
    if (figure) std::printf("figure %s %.3f ms\n", figure, percentile(samples, 0.99));
}

// Raises the descriptor limit as far as allowed and returns it.
rlim_t raise_descriptor_limit() {
    rlimit limit{};
    getrlimit(RLIMIT_NOFILE, &limit);
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_NOFILE, &limit);
    getrlimit(RLIMIT_NOFILE, &limit);
    return limit.rlim_cur;
}

// Raises the descriptor limit as far as allowed; each in-process client costs two descriptors
// (its socket and the server's), all clients sharing one io_context.
int client_capacity(int wanted) {
    const rlim_t fds = raise_descriptor_limit();
    const int by_fds = int(std::min<rlim_t>(fds, 1 << 22) - 64) / 2;
    std::printf("descriptor limit %llu: room for %d in-process clients\n",
                static_cast<unsigned long long>(fds), by_fds);
    return std::min(wanted, by_fds);
}

void bench_max_clients(int wanted) {
    const int cap = client_capacity(wanted);
    Server server(quiet_server());
    server.publish({network(11, 8, 1)});
    asio::io_context io(1);
    std::vector<std::unique_ptr<Client>> clients;
    const auto t0 = Clock::now();
    int connected = 0;
    std::string stop = "the bench's limit of " + std::to_string(cap) +
                       " (--max-clients, or the descriptors: two per in-process client)";
    while (int(clients.size()) < cap) {
        const int batch = std::min(256, cap - int(clients.size()));
        for (int i = 0; i < batch; ++i)
            clients.push_back(std::make_unique<Client>(io, client_for(server)));
        std::vector<Client*> all;
        for (auto& c : clients) all.push_back(c.get());
        const bool ok = spin_until(
            all,
            [&] {
                return std::all_of(all.begin(), all.end(),
                                   [](Client* c) { return c->weights_generation() == 1; });
            },
            10s);
        connected = int(std::count_if(all.begin(), all.end(),
                                      [](Client* c) { return c->weights_generation() == 1; }));
        if (!ok) {
            for (Client* c : all)
                if (c->weights_generation() != 1) {
                    stop = "a client failed: " + c->last_error();
                    break;
                }
            break;
        }
    }
    // All of them still served: one more publish reaches every client.
    std::vector<Client*> all;
    for (auto& c : clients) all.push_back(c.get());
    const auto tp = Clock::now();
    server.publish({network(11, 8, 2)});
    spin_until(
        all,
        [&] {
            return std::all_of(all.begin(), all.end(),
                               [](Client* c) { return c->weights_generation() == 2; });
        },
        20s);
    const int reached = int(std::count_if(all.begin(), all.end(),
                                          [](Client* c) { return c->weights_generation() == 2; }));
    std::printf(
        "clients: %d connected and served in %.1f s; stopped by %s; one publish reached "
        "%d of them in %.1f ms; server reports %llu open\n",
        connected, std::chrono::duration<double>(tp - t0).count(), stop.c_str(), reached,
        std::chrono::duration<double, std::milli>(Clock::now() - tp).count(),
        static_cast<unsigned long long>(server.stats().clients));
    std::printf("figure max_clients %d clients\n", std::min(connected, reached));
}

void bench_volume_fetch(int fetches, const char* figure, const BenchTls* tls = nullptr) {
    auto volume = std::make_shared<Volume>(Dims{181, 217, 181}, 1);
    for (std::size_t i = 0; i < volume->floats().size(); ++i) volume->floats()[i] = float(i % 251);
    Server server(quiet_server(tls));
    Scene scene;
    scene.volume = identify_volume(*volume);
    MaterialInfo brain;
    brain.id = 1;
    brain.style.name = "brain";
    brain.style.colour = {1, 1, 1};
    scene.materials = {brain};
    server.set_scene(scene);
    server.set_volume(volume);
    std::vector<double> rates;
    for (int i = 0; i < fetches; ++i) {
        Client client(client_for(server));
        std::vector<Client*> one{&client};
        if (!spin_until(
                one, [&] { return client.scene().has_value(); }, 5s)) {
            std::printf("volume fetch: no scene in 5 s: %s\n", client.last_error().c_str());
            continue;
        }
        const auto t0 = Clock::now();
        client.fetch_volume();
        spin_until(
            one, [&] { return client.volume_progress().state != FetchState::Fetching; }, 60s);
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        if (client.volume_progress().state != FetchState::Done) {
            std::printf("volume fetch failed (%s): %s\n",
                        to_string(client.volume_progress().state).c_str(),
                        client.volume_progress().error.c_str());
            continue;
        }
        rates.push_back(double(scene.volume.voxel_bytes()) / 1e6 / s);
    }
    std::printf(
        "volume fetch %s, 181x217x181 float32 (%.1f MB), hash-checked, %d runs: median "
        "%.0f MB/s\n",
        transport_of(server), double(scene.volume.voxel_bytes()) / 1e6, fetches,
        percentile(rates, 0.5));
    std::printf("figure %s %.0f MB/s\n", figure, percentile(rates, 0.5));
}

// Connect to SCENE, in ms, of each of `runs` clients with the right token, one after another.
std::vector<double> auth_connect_ms(const Server& server, int runs) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        auto options = client_for(server);
        options.token = "bench-token";
        const auto t0 = Clock::now();
        Client client(options);
        std::vector<Client*> one{&client};
        if (spin_until(
                one, [&] { return client.scene().has_value(); }, 10s))
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        else
            std::printf("authenticated client failed: %s\n", client.last_error().c_str());
    }
    return ms;
}

// Connect to SCENE with nothing else going on, plain and TLS (pinned fingerprint), alternating
// so both see the same machine load.
void bench_connect(const BenchTls& tls, int runs) {
    auto plain_options = quiet_server(), tls_options = quiet_server(&tls);
    plain_options.token = tls_options.token = "bench-token";
    Server plain(plain_options), secure(tls_options);
    for (Server* s : {&plain, &secure}) {
        s->set_scene(Scene{});
        s->publish({network(11, 8, 1)});
    }
    std::vector<double> plain_ms, tls_ms;
    for (int i = 0; i < runs; ++i) {
        for (double v : auth_connect_ms(plain, 1)) plain_ms.push_back(v);
        for (double v : auth_connect_ms(secure, 1)) tls_ms.push_back(v);
    }
    std::printf("connect to SCENE, %d runs each: plain median %.2f ms, TLS 1.3 median %.2f ms\n",
                runs, percentile(plain_ms, 0.5), percentile(tls_ms, 0.5));
    std::printf("figure connect_ms_plain %.2f ms\n", percentile(plain_ms, 0.5));
    std::printf("figure connect_ms_tls %.2f ms\n", percentile(tls_ms, 0.5));
}

// `unauth` connections that never send HELLO, from 16 per source address
// (127.1.x.y, as a botnet would), held open by this process; then a renderer with the right
// token connects. The server keeps only its handshake budget of them, dropping the oldest.
void bench_auth_connect_with_unauth(int unauth) {
    const rlim_t fds = raise_descriptor_limit();
    const int cap = int(std::min<rlim_t>(fds, 1 << 22) - 512) / 2;  // ours and the server's
    unauth = std::min(unauth, cap);
    ServerOptions options;  // the default budgets, unlike quiet_server()
    options.listen = {"127.0.0.1", 0};
    options.log = [](const std::string&) {};
    options.token = "bench-token";
    Server server(options);
    server.set_scene(Scene{});
    server.publish({network(11, 8, 1)});
    const auto quiet = auth_connect_ms(server, 20);

    asio::io_context io(1);
    std::vector<asio::ip::tcp::socket> held;
    held.reserve(std::size_t(unauth));
    const asio::ip::tcp::endpoint to(asio::ip::make_address("127.0.0.1"), server.port());
    const auto t0 = Clock::now();
    for (int i = 0; i < unauth; ++i) {
        const int a = i / 16;
        const auto from = "127.1." + std::to_string(a / 250) + "." + std::to_string(1 + a % 250);
        asio::ip::tcp::socket& s = held.emplace_back(io);
        s.open(asio::ip::tcp::v4());
        s.bind({asio::ip::make_address(from), 0});
        s.connect(to);
    }
    const double open_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto flooded = auth_connect_ms(server, 20);
    const auto st = server.stats();
    std::printf(
        "auth connect to SCENE, 20 runs: median %.2f ms (max %.2f) with nothing else; median "
        "%.2f ms (max %.2f) with %d connections that never send HELLO held (opened in %.1f s, "
        "16 per address); the server holds %llu in its handshake budget (%zu), dropped %llu\n",
        percentile(quiet, 0.5), percentile(quiet, 1.0), percentile(flooded, 0.5),
        percentile(flooded, 1.0), unauth, open_s, static_cast<unsigned long long>(st.handshaking),
        options.max_handshakes, static_cast<unsigned long long>(st.handshakes_evicted));
    std::printf("auth connect with them held, run by run (ms):");
    for (const double v : flooded) std::printf(" %.2f", v);
    std::printf("\n");
    std::printf("figure auth_connect_ms_with_%d_unauth %.2f ms\n", unauth,
                percentile(flooded, 0.5));
}

// Every level of a source read once into memory, so that a brick bench times the wire, not the
// voxels' computation.
class HeldPyramid final : public VoxelSource {
  public:
    explicit HeldPyramid(const VoxelSource& from) : layout_(from.layout()), name_(from.name()) {
        for (int k = 0; k < int(layout_.levels.size()); ++k) {
            const Dims& d = layout_.levels[k].dims;
            auto& bytes = levels_.emplace_back(std::size_t(d.count()) * voxel_bytes(layout_));
            from.read(k, {{0, 0, 0}, {d.x, d.y, d.z}}, std::as_writable_bytes(std::span(bytes)));
        }
    }
    const SourceLayout& layout() const override { return layout_; }
    std::string name() const override { return name_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        const Dims& d = layout_.levels[level].dims;
        const std::size_t voxel = voxel_bytes(layout_);
        const std::size_t row = std::size_t(box.hi[0] - box.lo[0]) * voxel;
        std::byte* to = out.data();
        for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
            for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, to += row)
                std::memcpy(
                    to, &levels_[level][std::size_t((z * d.y + y) * d.x + box.lo[0]) * voxel], row);
    }

  private:
    SourceLayout layout_;
    std::string name_;
    std::vector<std::vector<std::uint8_t>> levels_;
};

std::vector<BrickKey> level_bricks(const BrickGrid& grid, int level) {
    std::vector<BrickKey> keys;
    for (std::int64_t i = 0; i < grid.brick_count(); ++i) keys.push_back({level, grid.unlinear(i)});
    return keys;
}

struct BrickRun {
    double seconds = 0;
    BrickStats stats;
};

// One fresh RemoteSource fetching every brick of `level` the frame loop's way (request() once,
// then brick() until all came); the time from the request to the last brick held.
std::optional<BrickRun> fetch_level(const Server& server, int level) {
    auto remote = RemoteSource::open(client_for(server), 5s, 60s);
    const auto keys = level_bricks(remote->grid(level), level);
    const auto t0 = Clock::now();
    remote->request(keys);
    const auto until = t0 + 60s;
    while (!std::all_of(keys.begin(), keys.end(),
                        [&](const BrickKey& k) { return remote->brick(k); })) {
        if (Clock::now() > until) {
            std::printf("brick fetch: not all bricks in 60 s: %s\n",
                        remote->connection_error().c_str());
            return std::nullopt;
        }
        std::this_thread::sleep_for(100us);
    }
    return BrickRun{std::chrono::duration<double>(Clock::now() - t0).count(), remote->stats()};
}

const char* compression_name(int level) {
    return level == 0 ? "raw" : "DEFLATE level 1";
}

// bricks/s and MB/s (stored voxels) of level 1 of a 512^3 uint16 pyramid (64 bricks, 32 MiB).
void bench_brick_fetch(const HeldPyramid& pyramid, int compression, int fetches, const char* figure,
                       const BenchTls* tls = nullptr) {
    auto options = quiet_server(tls);
    options.brick_compression = compression;
    options.compress_bricks_on_loopback = true;  // what a peer on another host gets
    Server server(options);
    server.set_source(std::shared_ptr<const VoxelSource>(&pyramid, [](const VoxelSource*) {}), 1);
    std::vector<double> bricks_per_s, mb_per_s, wire_mb;
    double wire_fraction = 0;
    for (int i = 0; i < fetches; ++i) {
        const auto run = fetch_level(server, 1);
        if (!run) continue;
        bricks_per_s.push_back(double(run->stats.bricks_received) / run->seconds);
        mb_per_s.push_back(double(run->stats.voxel_bytes) / 1e6 / run->seconds);
        wire_mb.push_back(double(run->stats.bytes_received) / 1e6 / run->seconds);
        wire_fraction = double(run->stats.bytes_received) / double(run->stats.voxel_bytes);
    }
    std::printf(
        "brick fetch %s, %s, level 1 of a 512^3 uint16 pyramid (64 bricks of 64^3, 33.6 MB), "
        "hash-checked, %d runs: median %.0f bricks/s, %.0f MB/s of voxels (%.0f MB/s on the "
        "wire, %.0f %% of the voxels' bytes)\n",
        transport_of(server), compression_name(compression), fetches, percentile(bricks_per_s, 0.5),
        percentile(mb_per_s, 0.5), percentile(wire_mb, 0.5), 100 * wire_fraction);
    std::printf("figure %s_bricks_per_s %.0f bricks/s\n", figure, percentile(bricks_per_s, 0.5));
    std::printf("figure %s_mb_per_s %.0f MB/s\n", figure, percentile(mb_per_s, 0.5));
}

// What a renderer must receive before it can draw the coarsest levels, against the whole-volume
// fetch (float32 voxels in VOLUME_CHUNKs of 1 MiB, each with its 40 bytes of headers).
void bench_coarse_bytes(const HeldPyramid& pyramid) {
    auto options = quiet_server();
    options.compress_bricks_on_loopback = true;  // what a peer on another host gets
    Server server(options);
    server.set_source(std::shared_ptr<const VoxelSource>(&pyramid, [](const VoxelSource*) {}), 1);
    const std::uint64_t whole_voxels = std::uint64_t(pyramid.layout().dims().count()) * 4;
    const std::uint64_t chunks = (whole_voxels + (1u << 20) - 1) >> 20;
    const std::uint64_t whole = whole_voxels + chunks * (kHeaderBytes + kVolumeChunkHeaderBytes);
    const int levels = int(pyramid.layout().levels.size());
    for (int level = levels - 1; level >= levels - 2; --level) {
        const auto run = fetch_level(server, level);
        if (!run) continue;
        const std::uint64_t headers =
            run->stats.bricks_received * (kHeaderBytes + kBrickFieldsBytes);
        const std::uint64_t bytes =
            run->stats.bytes_received + run->stats.bricks_received * kHeaderBytes;
        const std::uint64_t raw = run->stats.voxel_bytes + headers;
        const Dims& d = pyramid.layout().levels[level].dims;
        std::printf(
            "level %d (%s, %llu bricks) of a 512^3 uint16 pyramid: %llu bytes on the wire with "
            "DEFLATE, %llu raw, headers included; the whole float32 volume: %llu bytes (%.0f and "
            "%.0f times as many)\n",
            level, to_string(d).c_str(),
            static_cast<unsigned long long>(run->stats.bricks_received),
            static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(raw),
            static_cast<unsigned long long>(whole), double(whole) / double(bytes),
            double(whole) / double(raw));
        if (level == levels - 1) {
            std::printf("figure coarsest_level_bytes_512_uint16 %llu bytes\n",
                        static_cast<unsigned long long>(bytes));
            std::printf("figure coarsest_level_bytes_512_uint16_raw %llu bytes\n",
                        static_cast<unsigned long long>(raw));
            std::printf("figure whole_volume_fetch_bytes_512 %llu bytes\n",
                        static_cast<unsigned long long>(whole));
        }
    }
}

// What DEFLATE saves and costs on every 64^3 brick of a real scan, stored as uint8 (its values are
// whole numbers 0..255): the share of bytes left, and encode / decode MB/s of voxels, one thread.
void bench_deflate_on_scan(const std::string& path) {
    const Volume v = load_volume(path);
    const BrickGrid grid(v.dims());
    BrickEncoder encoder(1);
    BrickDecoder decoder;
    std::uint64_t raw = 0, sent = 0, deflated = 0;
    double encode_s = 0, decode_s = 0;
    for (std::int64_t i = 0; i < grid.brick_count(); ++i) {
        const VoxelBox b = grid.box(grid.unlinear(i));
        std::vector<std::uint8_t> voxels;
        for (auto z = b.lo[2]; z < b.hi[2]; ++z)
            for (auto y = b.lo[1]; y < b.hi[1]; ++y)
                for (auto x = b.lo[0]; x < b.hi[0]; ++x)
                    voxels.push_back(std::uint8_t(std::clamp(v.at(x, y, z), 0.0f, 255.0f)));
        const auto t0 = Clock::now();
        const auto e = encoder.deflate(voxels);
        const auto t1 = Clock::now();
        if (e) decoder.decode(BrickEncoding::Deflate, *e, voxels.size());
        decode_s += std::chrono::duration<double>(Clock::now() - t1).count();
        encode_s += std::chrono::duration<double>(t1 - t0).count();
        raw += voxels.size();
        sent += e ? e->size() : voxels.size();
        deflated += e.has_value();
    }
    std::printf(
        "DEFLATE level 1 on the %lld bricks of %s (%s, as uint8): %.0f %% of the bytes left, %llu "
        "bricks deflated; encode %.0f MB/s, decode %.0f MB/s of voxels\n",
        static_cast<long long>(grid.brick_count()), path.c_str(), to_string(v.dims()).c_str(),
        100.0 * double(sent) / double(raw), static_cast<unsigned long long>(deflated),
        double(raw) / 1e6 / encode_s, double(raw) / 1e6 / decode_s);
    std::printf("figure brick_deflate_percent_colin27 %.0f %%\n",
                100.0 * double(sent) / double(raw));
    std::printf("figure brick_deflate_encode_mb_per_s %.0f MB/s\n", double(raw) / 1e6 / encode_s);
}

void bench_bricks(const Args& args, const BenchTls& tls) {
    const auto t0 = Clock::now();
    const HeldPyramid pyramid(volpaint::testing::PyramidTestSource({512, 512, 512}, 4));
    std::printf("brick bench: a 512^3 uint16 pyramid of 4 levels built in %.1f s\n",
                std::chrono::duration<double>(Clock::now() - t0).count());
    if (args.bricks_only) bench_volume_fetch(args.fetches, "volume_fetch_mb_per_s");
    bench_brick_fetch(pyramid, 0, args.fetches, "brick_fetch_raw");
    bench_brick_fetch(pyramid, 1, args.fetches, "brick_fetch");
    bench_brick_fetch(pyramid, 1, args.fetches, "brick_fetch_tls", &tls);
    bench_coarse_bytes(pyramid);
    if (!args.colin.empty()) bench_deflate_on_scan(args.colin);
}

int run_main(int argc, char** argv) {
    cli::Program cl("volpaint-bench-protocol",
                    "Wire latency, frame size, volume fetch and connection limits on 127.0.0.1.");
    Args args;
    declare_args(cl, args);
    if (!cl.parse(argc, argv)) return 0;
    if (args.bricks_only) {
        const BenchTls tls;
        bench_bricks(args, tls);
        return 0;
    }
    const auto frame = encode(WeightsMessage{1, {network(11, 8, 1)}});
    const auto rgb = encode(WeightsMessage{1, {network(42, 8, 1)}});
    std::printf("WEIGHTS frame, header included: 11-8-1 %zu bytes, 42-8-1 %zu bytes\n",
                frame.size(), rgb.size());
    std::printf("figure weights_frame_bytes_11x8 %zu bytes\n", frame.size());
    bench_latency(1, args.publishes, false, "publish_to_poll_p99_ms");
    bench_latency(64, args.publishes, false, "publish_to_poll_p99_ms_64_clients");
    bench_latency(64, args.publishes / 4, true, nullptr);
    bench_volume_fetch(args.fetches, "volume_fetch_mb_per_s");
    const BenchTls tls;
    bench_connect(tls, 40);
    bench_latency(1, args.publishes / 4, false, "publish_to_poll_p99_ms_tls", &tls);
    bench_volume_fetch(args.fetches, "volume_fetch_mb_per_s_tls", &tls);
    bench_bricks(args, tls);
    bench_auth_connect_with_unauth(args.unauth);
    bench_max_clients(args.max_clients);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-protocol", run_main, argc, argv);
}
