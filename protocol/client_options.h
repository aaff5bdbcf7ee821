#pragma once
// How a renderer's client connects to a trainer and what it accepts: its own header, so that the
// connection and lower protocol pieces need not include the public Client.
#include <chrono>
#include <functional>
#include <string>

#include "protocol/endpoint.h"
#include "protocol/scene.h"
#include "protocol/trainer_trust.h"

namespace volpaint::protocol {

struct ClientOptions {
    HostPort server{"127.0.0.1", kDefaultPort};
    std::string token;
    // Enabled: TLS first, and the trainer's certificate judged (protocol/trainer_trust.h)
    // before HELLO carries the token.
    ClientTls tls;
    std::string name = "volpaint-renderer";
    std::chrono::milliseconds connect_timeout{3000};
    std::chrono::milliseconds stale_after{3000};  // the server speaks at least every keepalive
    std::chrono::milliseconds dead_after{10000};  // then drop the connection and reconnect
    std::chrono::milliseconds backoff_initial{100};
    std::chrono::milliseconds backoff_max{2000};
    // A connection counts as good once it has stayed up this long: only then does the back-off
    // start again from backoff_initial. A trainer that is accepted and then refused at once
    // (a scene over the limits) is retried ever more slowly, not eight times a second.
    std::chrono::milliseconds backoff_reset_after{3000};
    std::chrono::microseconds poll_budget{2000};  // most time one poll() spends on handlers
    // What this renderer can take: a SCENE over them is refused on arrival (the connection is
    // dropped, the last good scene kept), a volume over max_volume_bytes is never allocated.
    SceneLimits limits;
    // Notes worth a line that are not errors (a trainer trusted on first use); default std::clog.
    std::function<void(const std::string&)> log;
};

}  // namespace volpaint::protocol
