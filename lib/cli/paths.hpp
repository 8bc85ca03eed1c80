// The tool frame's one check of the paths a run reads and writes, done before any work.
//
//   - No output may be an input or another output: paths are compared after making them
//     absolute and resolving symbolic links (std::filesystem::weakly_canonical), and files
//     that exist are also compared by identity (a hard link is the same file). An output
//     also claims <output>.partial, the name it is written under until complete.
//   - Every output must be writable: an existing output must not be a directory, and the
//     directory it goes to (or, when that does not exist yet, its nearest existing ancestor,
//     where the tool will create it) must accept a new file — tried by creating and removing
//     an empty probe file, which is what the real write will do (permissions, ACLs, a
//     read-only mount, root included).
// A collision is a UsageError (exit 1) naming both flags; an unwritable location an IoError
// (exit 4) naming the directory. Nothing has been read or written when either is thrown.
#pragma once

#include <string>
#include <vector>

namespace gs::cli {

enum class PathRole {
  input,       // read by the run
  output,      // a finished output; removed by the frame if the run fails after writing it
  scratch,     // written and kept on failure (a checkpoint): checked, never removed
  output_dir,  // a directory the run writes files into (gs-stats --tables)
};

struct PathUse {
  std::string flag;  // as the user wrote it: "-o", "--state-out", ...
  std::string path;
  PathRole role = PathRole::input;
};

// Throws UsageError or IoError as described above. Empty paths and "-" (standard output) are
// skipped.
void check_paths(const std::vector<PathUse>& uses);

// The absolute, link-resolved form used for the comparisons.
std::string resolved_path(const std::string& path);

}  // namespace gs::cli
