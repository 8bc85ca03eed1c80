#include "io/schema.hpp"

#include "core/error.hpp"

namespace gs::io {

void write_schema(File& file, const Schema& schema) {
  file.set_attr("/", "schema", schema.name);
  file.set_attr("/", "schema_version", static_cast<std::int64_t>(schema.version), "1");
}

std::string schema_of(const File& file) {
  return file.has_attr("/", "schema") ? file.attr_string("/", "schema") : "";
}

int require_schema(const File& file, const Schema& expected) {
  const std::string found = schema_of(file);
  if (found.empty()) {
    throw InputError(file.path() + ": not a granseis file (no schema attribute), expected " +
                     expected.name);
  }
  if (found != expected.name) {
    throw InputError(file.path() + ": is a " + found + " file, expected " + expected.name);
  }
  const auto version = file.attr_int("/", "schema_version");
  if (version < 1 || version > expected.version) {
    throw InputError(file.path() + ": " + found + " schema version " + std::to_string(version) +
                     " is not readable by this granseis (reads versions 1.." +
                     std::to_string(expected.version) + ")");
  }
  return static_cast<int>(version);
}

}  // namespace gs::io
