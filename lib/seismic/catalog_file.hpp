// Catalog files (schema granseis.catalog) and shuffled ensembles (granseis.shuffles).
// Layout in docs/schemas.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "seismic/catalog.hpp"
#include "seismic/ensemble.hpp"

namespace gs::seismic {

// Writes /events/{onset,duration,size,peak,replica}; the caller adds schema and provenance.
void write_catalog(io::File& file, const std::string& group, const Catalog& catalog);

// The /events attributes every catalog of series carries beside its columns (gs-events,
// gs-join; docs/schemas-analysis.md): what was cut, at which Udot_c, over how much time.
struct CatalogSummary {
  double threshold = 0;              // Udot_c [W]
  std::string rule = "fixed";        // @threshold_rule
  std::int64_t replicas = 0, samples = 0, censored_dropped = 0;
  double span = 0, active_time = 0;  // [s]
  double paper_active_fraction = 0;  // above the paper's 1e-6 W [1]
  double bridge_power = 0;           // @bridge_power [W]: rests above it joined (events.hpp); 0: none
  std::vector<double> per_replica;   // /threshold/per_replica [W]: the floor rule per replica; empty for fixed

  double active_fraction() const { return span > 0 ? active_time / span : 0; }
};
// Sets them on /events (and @threshold_paper, @active_fraction).
void write_catalog_summary(io::File& file, const CatalogSummary& summary);
// Reads them; InputError naming the file and attribute where one is missing (a catalog
// written before issue 15 has no @span).
CatalogSummary read_catalog_summary(const io::File& file);
// Reads and validates a catalog group; errors name file and dataset.
Catalog read_catalog(const io::File& file, const std::string& group = "/events");
// Opens a granseis.catalog file and reads /events.
Catalog load_catalog(const std::string& path);

// An ensemble of K shuffles: /shuffles/{onset,duration,size,peak} of shape (K, n),
// /shuffles/replica of shape (n,) (replica blocks are not permuted) and /shuffles@model,
// the null model's name (null_model_name; v2, absent in v1 files: the paper's shuffle).
void write_shuffles(io::File& file, const std::vector<Catalog>& shuffles);
// The same file from an ensemble streamed member by member (one row written at a time):
// gs-shuffle's memory is one catalog, whatever K is. Members must have equal lengths.
void write_shuffles(io::File& file, const Ensemble& shuffles);
std::vector<Catalog> load_shuffles(const std::string& path);
// /shuffles@model of an open shuffles file; paper when absent (v1). InputError if unknown.
NullModel shuffles_model(const io::File& file);

// A granseis.shuffles file as an Ensemble: the constructor opens it and checks the schema
// and the shapes (every /shuffles dataset (K, n), the replica column (n,)); each pass reads
// the members row by row (an HDF5 hyperslab: one member in memory) and validates each as
// load_shuffles does. Errors throw gs::InputError naming the file (a member that cannot be
// read during a pass: ShufflesFileError, naming the member too).
struct ShufflesFileError : InputError {  // a member that cannot be read (names file, member)
  using InputError::InputError;
};

class ShufflesFile : public Ensemble {
 public:
  explicit ShufflesFile(const std::string& path);
  std::size_t size() const override { return k_; }
  std::size_t events() const { return replica_.size(); }
  void for_each(const Visitor& visit) const override;
  void for_each_owned(const OwningVisitor& visit) const override;
  // Member k alone (one row of each dataset); UsageError if k >= size().
  Catalog member(std::size_t k) const;
  NullModel model() const override { return model_; }
  double block() const override { return block_; }  // @block (absent: 0)

 private:
  std::string path_;
  io::File file_;
  std::size_t k_ = 0;
  std::vector<std::int32_t> replica_;
  NullModel model_ = NullModel::paper;
  double block_ = 0;
};

}  // namespace gs::seismic
