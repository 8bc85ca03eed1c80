// Joining catalogs cut at one Udot_c into one (gs-join): the events of runs whose series are
// no longer on the machine (only their catalogs were kept) beside those of new runs. Each
// input's replicas stay separate runs, renumbered after the previous inputs'; a gap in time
// between two pieces of one run is a seam, as between replicas (tau never crosses it).
//
// What adds up is added (events, span, time above Udot_c, samples, censored events); the
// fraction above the paper's 1e-6 W is the sample-weighted mean. The power percentiles and
// the floor rule's numbers are of one series set each and cannot be pooled from catalogs, so
// a joined catalog has none (the inputs keep theirs).
#pragma once

#include <string>
#include <vector>

#include "seismic/catalog.hpp"
#include "seismic/catalog_file.hpp"

namespace gs::seismic {

// A granseis.catalog file's events and the attributes a join needs.
struct CatalogPart {
  std::string path;
  Catalog catalog;
  CatalogSummary summary;
};

// Reads one; InputError naming the file and attribute where one is missing (@span: a
// catalog written before issue 15 cannot be joined) or the replica ids are outside
// [0, @replicas).
CatalogPart read_catalog_part(const std::string& path);

struct JoinedCatalog {
  Catalog catalog;
  CatalogSummary summary;  // rule "joined: [1] <rule of the first>; [2] ..."; per_replica only where every part has it
};

// InputError (naming both files and values) unless every part's Udot_c equals the first's to
// a relative 1e-9 (a value passed on as printed decimal digits); UsageError for no parts.
JoinedCatalog join_catalogs(const std::vector<CatalogPart>& parts);

}  // namespace gs::seismic
