// A file's bytes, read whole: the one reader behind every input format
// (surfaces, tet meshes, TetGen's side files, Abaqus includes).
#pragma once
#include <string>

namespace tetfront::io {

// True with the file's bytes appended to `bytes`; false with `why`
// ("cannot open: <reason>" or "cannot read: <reason>", the reason from
// strerror) when it cannot be opened or read.
bool read_whole_file(const std::string& path, std::string& bytes, std::string& why);

// The file's bytes; throws InputError "PATH: error: WHY" when it cannot be
// opened or read.
std::string read_whole_file(const std::string& path);

}  // namespace tetfront::io
