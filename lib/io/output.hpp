// The one way tools write a finished output: schema, data, provenance, then rename.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "io/atomic_output.hpp"
#include "io/provenance.hpp"
#include "io/schema.hpp"
#include "io/table.hpp"

namespace gs::io {

// Creates <path>.partial, stamps the schema, calls fill(file), writes provenance and
// renames the file to <path>. On any exception the partial file is removed.
void write_output(const std::string& path, const Schema& schema, const Provenance& provenance,
                  const std::function<void(File&)>& fill);

// Several outputs of one run, all or nothing. Each add_* writes its output completely, to
// <path>.partial; commit() renames them to their final names, in the order added, only once
// every one is complete. An exception before commit() (or destroying the set uncommitted)
// removes every partial it wrote, so a failed run leaves no finished-looking output beside a
// missing one. Add the output a reader takes as "the run is done" (gs-stats: stats.h5) last:
// the renames are not one atomic step, but nothing is renamed before all data are written.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();
  void add_hdf5(const std::string& path, const Schema& schema, const Provenance& provenance,
                const std::function<void(File&)>& fill);
  void add_text(const std::string& path, const std::string& text);
  void add_tables(const std::string& path, const std::vector<TableBlock>& blocks);
  void commit();

 private:
  std::vector<std::string> paths_;  // final paths; <path>.partial holds each until commit
  bool done_ = false;
};

}  // namespace gs::io
