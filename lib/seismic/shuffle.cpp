// Null-model shuffles; the construction is documented in shuffle.hpp.
#include "seismic/shuffle.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "seismic/random.hpp"

namespace gs::seismic {

const char* null_model_name(NullModel model) {
  return model == NullModel::whole_event ? "whole_event" : "paper";
}

NullModel parse_null_model(const std::string& name) {
  if (name == "paper") return NullModel::paper;
  if (name == "whole_event" || name == "whole-event") return NullModel::whole_event;
  throw UsageError("null model '" + name + "': expected paper or whole-event");
}

namespace {

Catalog shuffle_whole_events(const Catalog& catalog, Rng& rng, double block) {
  Catalog out = catalog;
  std::vector<std::size_t> perm;
  std::vector<double> rest;
  for (const auto& [b, e] : shuffle_ranges(catalog, block)) {
    const std::size_t m = e - b;
    if (m < 2) continue;
    rest.resize(m - 1);
    for (std::size_t i = b + 1; i < e; ++i) {
      const double tw = catalog.onset[i] - catalog.onset[i - 1] - catalog.duration[i - 1];
      if (tw < -1e-9 * (std::abs(catalog.onset[i]) + catalog.duration[i - 1]))
        throw InputError("whole-event shuffle: event " + std::to_string(i) + " starts " + std::to_string(-tw) +
                         " s before event " + std::to_string(i - 1) +
                         " ends (overlapping events have no rest time to permute)");
      rest[i - b - 1] = tw > 0 ? tw : 0.0;
    }
    perm.resize(m);
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    rng.shuffle(perm);
    for (std::size_t i = 0; i < m; ++i) {
      out.size[b + i] = catalog.size[b + perm[i]];
      out.duration[b + i] = catalog.duration[b + perm[i]];
      out.peak[b + i] = catalog.peak[b + perm[i]];
    }
    rng.shuffle(rest);
    double t = catalog.onset[b];
    for (std::size_t i = 1; i < m; ++i) {
      t += out.duration[b + i - 1] + rest[i - 1];
      out.onset[b + i] = t;
    }
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> shuffle_ranges(const Catalog& catalog, double block) {
  if (!(std::isfinite(block) && block >= 0))
    throw UsageError("shuffle block must be finite and >= 0 [s], not " + std::to_string(block));
  const auto replicas = catalog.replica_ranges();
  if (block == 0) return replicas;
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& [b, e] : replicas) {
    std::size_t start = b;
    for (std::size_t i = b + 1; i < e; ++i)
      if (std::floor(catalog.onset[i] / block) != std::floor(catalog.onset[i - 1] / block)) {
        out.emplace_back(start, i);
        start = i;
      }
    out.emplace_back(start, e);
  }
  return out;
}

Catalog shuffle_catalog(const Catalog& catalog, std::uint64_t seed, NullModel model, double block) {
  catalog.validate();
  Rng rng(seed);
  if (model == NullModel::whole_event) return shuffle_whole_events(catalog, rng, block);
  Catalog out = catalog;
  std::vector<std::size_t> perm;
  for (const auto& [b, e] : shuffle_ranges(catalog, block)) {
    const std::size_t m = e - b;
    if (m < 2) continue;
    perm.resize(m);
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    rng.shuffle(perm);
    for (std::size_t i = 0; i < m; ++i) {
      out.size[b + i] = catalog.size[b + perm[i]];
      out.peak[b + i] = catalog.peak[b + perm[i]];
    }
    // Pair j (0..m−2) is (T_{b+j}, tau_{b+j+1}); tau_w follows from them.
    perm.resize(m - 1);
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    rng.shuffle(perm);
    double t = catalog.onset[b];
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const std::size_t p = b + perm[j];
      out.duration[b + j] = catalog.duration[p];
      t += catalog.onset[p + 1] - catalog.onset[p];
      out.onset[b + j + 1] = t;
    }
  }
  return out;
}

void shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed, std::size_t K,
                      const std::function<void(std::size_t, const Catalog&)>& visit, NullModel model,
                      double block) {
  for (std::size_t k = 0; k < K; ++k) visit(k, shuffle_catalog(catalog, derive_seed(master_seed, k), model, block));
}

void ShuffledEnsemble::for_each_owned(const OwningVisitor& visit) const {
  for (std::size_t k = 0; k < k_; ++k) visit(k, shuffle_catalog(catalog_, derive_seed(seed_, k), model_, block_));
}

std::vector<Catalog> shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed,
                                      std::size_t K, NullModel model, double block) {
  std::vector<Catalog> out;
  out.reserve(K);
  shuffle_ensemble(
      catalog, master_seed, K, [&out](std::size_t, const Catalog& c) { out.push_back(c); }, model, block);
  return out;
}

}  // namespace gs::seismic
