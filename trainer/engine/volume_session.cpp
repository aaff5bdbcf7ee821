#include "trainer/engine/volume_session.h"

#include <filesystem>
#include <stdexcept>

#include "common/volume/volume_hash.h"
#include "trainer/engine/session_location.h"

namespace volpaint {

namespace {

std::string file_name(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

// The session at `path`, refused when it was saved on another volume than `hash`.
Session session_of(const std::string& path, const std::string& volume_path,
                   const std::string& hash) {
    Session session = load_session(path);
    if (!session.volume_hash.empty() && session.volume_hash != hash)
        throw std::runtime_error(path + ": a session of another volume (hash " +
                                 session.volume_hash + "; " + volume_path + " has " + hash +
                                 "); name another session, or none for this volume's own");
    return session;
}

}  // namespace

OpenedVolume open_volume_session(const VolumeSessionRequest& r, const OpenProgress& progress) {
    const auto report = [&progress](const std::string& step, double fraction) {
        if (progress) progress(step, fraction);
    };
    report("reading " + file_name(r.volume_path), 0.02);
    // Coarser levels are built once for a big file without them: the longest step of a first
    // open (a minute for 2048^3); its bar runs from empty to full on its own.
    EngineVolume volume = open_engine_volume(r.volume_path, r.load, [&](double f) {
        report("building coarser levels of " + file_name(r.volume_path) + " (once)", f);
    });
    report("hashing the voxels", 0.5);
    OpenedVolume o;
    o.hash = source_hash(volume);
    o.session_path = r.session_path.empty() ? default_session_path(o.hash) : r.session_path;
    report("features and normalisation", 0.7);
    if (std::filesystem::exists(o.session_path)) {
        const Session session = session_of(o.session_path, r.volume_path, o.hash);
        o.view = session.view;
        try {
            o.engine = Engine::restore(volume, session);
        } catch (const SessionError& e) {  // what does not fit this volume, without the file
            throw SessionError(o.session_path + ": " + e.what());
        }
        o.restored = true;
    } else {
        o.engine = std::make_unique<Engine>(volume, r.spec_for(volume.overview()), r.training);
    }
    report("done", 1);
    return o;
}

}  // namespace volpaint
