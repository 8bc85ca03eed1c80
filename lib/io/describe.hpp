// A human-readable account of any granseis (or foreign) HDF5 file: what gs-info prints.
#pragma once

#include <ostream>

#include "io/hdf5.hpp"

namespace gs::io {

// Schema, provenance, every group's attributes (with units), every dataset with shape and
// unit, then a summary of what the data mean (particles, overlaps, series length, events).
void describe(const File& file, std::ostream& out);

}  // namespace gs::io
