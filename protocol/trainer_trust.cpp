#include "protocol/trainer_trust.h"

#include <sstream>
#include <stdexcept>

#include "protocol/private_file.h"
#include "protocol/tls.h"

namespace volpaint::protocol {

namespace {

// A known-trainers file is a few lines per trainer; one near this size is not one.
constexpr std::size_t kMaxKnownTrainersBytes = 1 << 20;

std::string where(const std::filesystem::path& file, int line) {
    return quoted_path(file) + " line " + std::to_string(line);
}

TrustVerdict refuse(std::string why) {
    return {false, std::move(why)};
}

TrustVerdict judge_pinned(const std::string& pinned, const std::string& server,
                          const std::string& presented) {
    std::string want;
    try {
        want = canonical_fingerprint(pinned);
    } catch (const std::invalid_argument& e) {
        return refuse(std::string("--tls-fingerprint: ") + e.what());
    }
    if (presented == want) return {true, ""};
    return refuse("TLS: the trainer at " + server + " presented certificate " + presented +
                  ", not the pinned " + want + ": refusing it (the token was not sent)");
}

TrustVerdict judge_known(const KnownTrainers& known, const std::string& server,
                         const std::string& presented) {
    try {
        if (const auto entry = known.find(server)) {
            if (entry->fingerprint == presented) return {true, ""};
            return refuse("TLS: the trainer at " + server + " presented certificate " + presented +
                          ", but " + where(known.file(), entry->line) + " trusts " +
                          entry->fingerprint +
                          ": refusing it (the token was not sent). If the trainer's identity "
                          "was changed on purpose, delete that line");
        }
        known.add(server, presented);
    } catch (const std::exception& e) {
        return refuse(std::string("TLS: ") + e.what());
    }
    return {true, "TLS: trusting the trainer at " + server + " on first use, certificate " +
                      presented + " (kept in " + quoted_path(known.file()) + ")"};
}

}  // namespace

TrustVerdict judge_trainer(const ClientTls& tls, const std::string& server,
                           const std::string& presented) {
    if (presented.empty()) return refuse("TLS: the trainer at " + server + " sent no certificate");
    if (!tls.fingerprint.empty()) return judge_pinned(tls.fingerprint, server, presented);
    if (tls.known_trainers.empty())
        return refuse("TLS: no --tls-fingerprint and no known-trainers file to check " + server +
                      "'s certificate " + presented + " against");
    return judge_known(KnownTrainers(tls.known_trainers), server, presented);
}

std::optional<KnownTrainers::Entry> KnownTrainers::find(const std::string& server) const {
    // Trust decided by a file others may change is no trust: checked as ssh checks its own.
    const auto bytes = read_private_file(file_, Readers::Anyone, kMaxKnownTrainersBytes);
    if (!bytes) return std::nullopt;  // no file yet: nothing known
    std::istringstream in(*bytes);
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        const auto hash = text.find('#');
        std::istringstream fields(text.substr(0, hash));
        std::string host_port, fingerprint, extra;
        if (!(fields >> host_port)) continue;  // blank or comment
        if (!(fields >> fingerprint) || (fields >> extra))
            throw std::runtime_error(where(file_, line) + ": expected 'HOST:PORT SHA256:...'");
        if (host_port != server) continue;
        try {
            return Entry{canonical_fingerprint(fingerprint), line};
        } catch (const std::invalid_argument& e) {
            throw std::runtime_error(where(file_, line) + ": " + e.what());
        }
    }
    return std::nullopt;
}

void KnownTrainers::add(const std::string& server, const std::string& fingerprint) const {
    // Never through a link: one to /dev/null would make every connection a first one.
    append_private_file(file_, server + ' ' + fingerprint + '\n');
}

}  // namespace volpaint::protocol
