#include "io/output.hpp"

namespace gs::io {

void write_output(const std::string& path, const Schema& schema, const Provenance& provenance,
                  const std::function<void(File&)>& fill) {
  AtomicOutput out(path);
  write_schema(out.file(), schema);
  fill(out.file());
  write_provenance(out.file(), provenance);
  out.commit();
}

}  // namespace gs::io
