#include "io/output.hpp"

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

}  // namespace gs::io
