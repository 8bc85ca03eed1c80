// Catalog files (schema granseis.catalog) and shuffled ensembles (granseis.shuffles).
// Layout in docs/schemas.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/hdf5.hpp"
#include "seismic/catalog.hpp"

namespace gs::seismic {

// Writes /events/{onset,duration,size,peak,replica}; the caller adds schema and provenance.
void write_catalog(io::File& file, const std::string& group, const Catalog& catalog);
// Reads and validates a catalog group; errors name file and dataset.
Catalog read_catalog(const io::File& file, const std::string& group = "/events");
// Opens a granseis.catalog file and reads /events.
Catalog load_catalog(const std::string& path);

// An ensemble of K shuffles: /shuffles/{onset,duration,size,peak} of shape (K, n) and
// /shuffles/replica of shape (n,) (replica blocks are not permuted).
void write_shuffles(io::File& file, const std::vector<Catalog>& shuffles);
std::vector<Catalog> load_shuffles(const std::string& path);

}  // namespace gs::seismic
