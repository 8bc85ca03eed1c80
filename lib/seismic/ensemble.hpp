// An ensemble of shuffled catalogs (the null model) as a source that hands out one member
// at a time, as often as asked: for_each(visit) calls visit(k, member) for k = 0..size()−1
// in order, and a member lives only for its call. gs-stats makes a few passes over the
// ensemble this way instead of holding it (memory O(one catalog), not O(K catalogs)).
//
//   EnsembleView       members already in memory (a std::vector<Catalog>, not copied)
//   ShuffledEnsemble   shuffle_catalog(catalog, derive_seed(seed, k)), made afresh in every
//                      pass (shuffle.hpp) — the members gs-shuffle would write
//   ShufflesFile       the rows of a granseis.shuffles file, read one at a time
//                      (catalog_file.hpp)
//
// model() says which null model made the members (shuffle.hpp): the paper's (sizes apart
// from durations) or whole events (size, duration and peak together).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "seismic/catalog.hpp"

namespace gs::seismic {

enum class NullModel { paper, whole_event };

// "paper", "whole_event" (as stored in /shuffles@model); parse_null_model also takes
// "whole-event" (the command-line spelling) and throws gs::UsageError otherwise.
const char* null_model_name(NullModel model);
NullModel parse_null_model(const std::string& name);

class Ensemble {
 public:
  using Visitor = std::function<void(std::size_t, const Catalog&)>;
  // The same pass with each member handed over, for a caller that keeps a few at a time (gs-stats
  // works on a batch of members in parallel). The default copies what for_each gives; a source
  // that makes its members afresh moves them.
  using OwningVisitor = std::function<void(std::size_t, Catalog&&)>;
  virtual ~Ensemble() = default;
  virtual std::size_t size() const = 0;
  virtual void for_each(const Visitor& visit) const = 0;
  virtual void for_each_owned(const OwningVisitor& visit) const {
    for_each([&visit](std::size_t k, const Catalog& member) { visit(k, Catalog(member)); });
  }
  virtual NullModel model() const { return NullModel::paper; }
  // The shuffles' block [s] (shuffle.hpp; 0: whole replicas).
  virtual double block() const { return 0; }
};

class EnsembleView : public Ensemble {
 public:
  explicit EnsembleView(const std::vector<Catalog>& members, NullModel model = NullModel::paper)
      : members_(members), model_(model) {}
  std::size_t size() const override { return members_.size(); }
  void for_each(const Visitor& visit) const override {
    for (std::size_t k = 0; k < members_.size(); ++k) visit(k, members_[k]);
  }
  NullModel model() const override { return model_; }

 private:
  const std::vector<Catalog>& members_;
  NullModel model_;
};

}  // namespace gs::seismic
