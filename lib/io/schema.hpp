// Schema names and versions: every granseis file says what it is.
//
// The root group carries string attribute "schema" (e.g. "granseis.state") and integer
// attribute "schema_version". Versions only add datasets, never redefine one (GSD's rule), so
// a reader accepts any version up to the one it knows and refuses newer files with a message
// that says which version it supports. Each schema is documented in docs/schemas.md.
#pragma once

#include <string>

#include "io/hdf5.hpp"

namespace gs::io {

struct Schema {
  std::string name;
  int version;
};

void write_schema(File& file, const Schema& schema);

// Throws InputError "FILE: is a <found> file, expected <name>" or "... version N is newer
// than this granseis reads (M)". Returns the file's version.
int require_schema(const File& file, const Schema& expected);

// The schema name of any granseis file, or "" for a foreign HDF5 file.
std::string schema_of(const File& file);

}  // namespace gs::io
