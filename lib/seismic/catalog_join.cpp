#include "seismic/catalog_join.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"

namespace gs::seismic {

namespace {

std::string printed(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.10g", v);
  return s;
}

}  // namespace

CatalogPart read_catalog_part(const std::string& path) {
  const auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kCatalogSchema);
  CatalogPart p{path, read_catalog(f), read_catalog_summary(f)};
  for (std::size_t i = 0; i < p.catalog.count(); ++i)
    if (p.catalog.replica[i] < 0 || p.catalog.replica[i] >= p.summary.replicas)
      throw InputError(path + ": /events/replica: event " + std::to_string(i) + " has replica " +
                       std::to_string(p.catalog.replica[i]) + ", outside 0.." + std::to_string(p.summary.replicas - 1));
  return p;
}

JoinedCatalog join_catalogs(const std::vector<CatalogPart>& parts) {
  if (parts.empty()) throw UsageError("join: no catalogs to join");
  JoinedCatalog j;
  CatalogSummary& s = j.summary;
  s.threshold = parts.front().summary.threshold;
  s.bridge_power = parts.front().summary.bridge_power;
  s.rule = "joined:";
  bool all_per_replica = true;
  double paper_samples = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const CatalogPart& p = parts[k];
    const CatalogSummary& q = p.summary;
    if (std::abs(q.threshold - s.threshold) > 1e-9 * s.threshold)
      throw InputError(p.path + ": Udot_c = " + printed(q.threshold) + " W, but " + parts.front().path + " has " +
                       printed(s.threshold) + " W: an event would not mean the same in both");
    if (q.bridge_power != parts.front().summary.bridge_power)
      throw InputError(p.path + ": rests bridged above " + printed(q.bridge_power) + " W, but " + parts.front().path +
                       " above " + printed(parts.front().summary.bridge_power) + " W (0: none): an event would not mean the same in both");
    const auto offset = static_cast<std::int32_t>(s.replicas);
    for (std::size_t i = 0; i < p.catalog.count(); ++i)
      j.catalog.push_back(p.catalog.onset[i], p.catalog.duration[i], p.catalog.size[i], p.catalog.peak[i],
                          offset + p.catalog.replica[i]);
    s.rule += (k ? "; [" : " [") + std::to_string(k + 1) + "] " + q.rule;
    s.replicas += q.replicas;
    s.span += q.span;
    s.active_time += q.active_time;
    s.samples += q.samples;
    s.censored_dropped += q.censored_dropped;
    paper_samples += q.paper_active_fraction * static_cast<double>(q.samples);
    all_per_replica = all_per_replica && !q.per_replica.empty();
  }
  s.paper_active_fraction = s.samples > 0 ? paper_samples / static_cast<double>(s.samples) : 0;
  if (all_per_replica)
    for (const auto& p : parts) s.per_replica.insert(s.per_replica.end(), p.summary.per_replica.begin(), p.summary.per_replica.end());
  j.catalog.validate();
  return j;
}

}  // namespace gs::seismic
