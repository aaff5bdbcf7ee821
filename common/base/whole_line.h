#pragma once
// Log lines that arrive whole. The trainer's server thread logs while its training thread draws
// progress, each a line at a time; written piece by piece (text, then '\n'; or a FILE buffer
// flushed when full) their bytes interleave mid-line when both streams reach one terminal or file.
// Every piece here goes out in one write(2) (the kernel keeps one write to a pipe of up to
// PIPE_BUF bytes, and in practice to a terminal or an O_APPEND file, in one piece), under the
// FILE's own lock, after whatever that FILE still buffered.
#include <cstdio>
#include <string_view>

namespace volpaint {

// `text` then '\n' in one write.
void write_whole_line(std::FILE* file, std::string_view text);
// `text` (a progress bar redrawn in place: no newline) in one write.
void write_at_once(std::FILE* file, std::string_view text);

}  // namespace volpaint
