#pragma once
// Reading a volume in a child process, for the readers whose library can end the process: GDCM
// answers some malformed DICOM with a failed assertion (SIGABRT), not an exception. In a forked
// child that takes only the child down; the caller, a painting session among them, gets a
// VolumeError and carries on. The child's volume comes back through one memfd (no pipe), which
// the parent maps prefaulted and copies from: two more copies of the voxels than a read in this
// process. scripts/bench_volume_io.sh on 2 shared cores: the fork from a parent holding 1 GiB
// 23-36 ms (fork shares its pages), a 256^3 float volume handed back 0.44 s more than made here
// (where one first-touch copy of it takes 0.16 s), pydicom's CT_small.dcm loaded in 17 ms.
#include <functional>
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

// Runs `read` in a forked child and returns its volume. A VolumeError it throws comes back with
// its file and reason, any other exception as a VolumeError naming `path`. A child that dies of
// a signal throws VolumeError(path, died + " (" + the signal's description + ")"). Where the
// system cannot fork (no memory for it), `read` runs in this process.
Volume read_in_child(const std::string& path, const std::function<Volume()>& read,
                     const std::string& died);

}  // namespace volpaint
