#include "io/output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/fault.hpp"

namespace gs::io {

void write_output(const std::string& path, const Schema& schema, const Provenance& provenance,
                  const std::function<void(File&)>& fill) {
  AtomicOutput out(path);
  write_schema(out.file(), schema);
  fill(out.file());
  write_provenance(out.file(), provenance);
  fault_point("output-commit");
  out.commit();
}

// Each output is made complete under <path>.partial by the single-output writers (which
// themselves go through <path>.partial.partial), then renamed in commit().
void OutputSet::add_hdf5(const std::string& path, const Schema& schema, const Provenance& provenance,
                         const std::function<void(File&)>& fill) {
  paths_.push_back(path);
  write_output(partial_path(path), schema, provenance, fill);
}

void OutputSet::add_text(const std::string& path, const std::string& text) {
  paths_.push_back(path);
  write_text(partial_path(path), text);
}

void OutputSet::add_tables(const std::string& path, const std::vector<TableBlock>& blocks) {
  paths_.push_back(path);
  write_tables(partial_path(path), blocks);
}

void OutputSet::commit() {
  fault_point("output-set-commit");
  // Each partial was synced to disk when it was made; the renames need no second fsync.
  for (const std::string& p : paths_)
    if (std::rename(partial_path(p).c_str(), p.c_str()) != 0)
      throw IoError(p + ": cannot rename finished output into place: " + std::strerror(errno));
  done_ = true;
}

OutputSet::~OutputSet() {
  if (done_) return;
  for (const std::string& p : paths_) std::remove(partial_path(p).c_str());
}

}  // namespace gs::io
