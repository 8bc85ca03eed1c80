// The one way tools write a finished output: schema, data, provenance, then rename.
#pragma once

#include <functional>
#include <string>

#include "io/atomic_output.hpp"
#include "io/provenance.hpp"
#include "io/schema.hpp"

namespace gs::io {

// Creates <path>.partial, stamps the schema, calls fill(file), writes provenance and
// renames the file to <path>. On any exception the partial file is removed.
void write_output(const std::string& path, const Schema& schema, const Provenance& provenance,
                  const std::function<void(File&)>& fill);

}  // namespace gs::io
