// Null-model shuffles; the construction is documented in shuffle.hpp.
#include "seismic/shuffle.hpp"

#include <numeric>

#include "seismic/random.hpp"

namespace gs::seismic {

Catalog shuffle_catalog(const Catalog& catalog, std::uint64_t seed) {
  catalog.validate();
  Rng rng(seed);
  Catalog out = catalog;
  std::vector<std::size_t> perm;
  for (const auto& [b, e] : catalog.replica_ranges()) {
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
                      const std::function<void(std::size_t, const Catalog&)>& visit) {
  for (std::size_t k = 0; k < K; ++k) visit(k, shuffle_catalog(catalog, derive_seed(master_seed, k)));
}

std::vector<Catalog> shuffle_ensemble(const Catalog& catalog, std::uint64_t master_seed,
                                      std::size_t K) {
  std::vector<Catalog> out;
  out.reserve(K);
  shuffle_ensemble(catalog, master_seed, K,
                   [&out](std::size_t, const Catalog& c) { out.push_back(c); });
  return out;
}

}  // namespace gs::seismic
