#include "seismic/catalog_join.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"

namespace gs::seismic {

namespace {

double required_double(const io::File& f, const char* attr) {
  if (!f.has_attr("/events", attr))
    throw InputError(f.path() + ": /events@" + attr + " is missing (written by an older gs-events?); cannot join it");
  return f.attr_double("/events", attr);
}

std::int64_t required_int(const io::File& f, const char* attr) {
  if (!f.has_attr("/events", attr))
    throw InputError(f.path() + ": /events@" + attr + " is missing (written by an older gs-events?); cannot join it");
  return f.attr_int("/events", attr);
}

std::string printed(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.10g", v);
  return s;
}

}  // namespace

CatalogPart read_catalog_part(const std::string& path) {
  const auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kCatalogSchema);
  CatalogPart p;
  p.path = path;
  p.catalog = read_catalog(f);
  p.threshold = required_double(f, "threshold");
  p.rule = f.has_attr("/events", "threshold_rule") ? f.attr_string("/events", "threshold_rule") : "fixed";
  p.replicas = required_int(f, "replicas");
  p.span = required_double(f, "span");
  p.active_time = required_double(f, "active_time");
  p.samples = required_int(f, "samples");
  p.censored_dropped = required_int(f, "censored_dropped");
  p.paper_active_fraction = required_double(f, "paper_active_fraction");
  if (f.exists("/threshold/per_replica"))
    p.per_replica = f.read_doubles("/threshold/per_replica", static_cast<long long>(p.replicas));
  for (std::size_t i = 0; i < p.catalog.count(); ++i)
    if (p.catalog.replica[i] < 0 || p.catalog.replica[i] >= p.replicas)
      throw InputError(path + ": /events/replica: event " + std::to_string(i) + " has replica " +
                       std::to_string(p.catalog.replica[i]) + ", outside 0.." + std::to_string(p.replicas - 1));
  return p;
}

JoinedCatalog join_catalogs(const std::vector<CatalogPart>& parts) {
  if (parts.empty()) throw UsageError("join: no catalogs to join");
  JoinedCatalog j;
  j.threshold = parts.front().threshold;
  j.rule = "joined:";
  bool all_per_replica = true;
  double paper_samples = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const CatalogPart& p = parts[k];
    if (std::abs(p.threshold - j.threshold) > 1e-9 * j.threshold)
      throw InputError(p.path + ": Udot_c = " + printed(p.threshold) + " W, but " + parts.front().path + " has " +
                       printed(j.threshold) + " W: an event would not mean the same in both");
    const auto offset = static_cast<std::int32_t>(j.replicas);
    for (std::size_t i = 0; i < p.catalog.count(); ++i)
      j.catalog.push_back(p.catalog.onset[i], p.catalog.duration[i], p.catalog.size[i], p.catalog.peak[i],
                          offset + p.catalog.replica[i]);
    j.rule += (k ? "; [" : " [") + std::to_string(k + 1) + "] " + p.rule;
    j.replicas += p.replicas;
    j.span += p.span;
    j.active_time += p.active_time;
    j.samples += p.samples;
    j.censored_dropped += p.censored_dropped;
    paper_samples += p.paper_active_fraction * static_cast<double>(p.samples);
    all_per_replica = all_per_replica && !p.per_replica.empty();
  }
  j.paper_active_fraction = j.samples > 0 ? paper_samples / static_cast<double>(j.samples) : 0;
  if (all_per_replica)
    for (const auto& p : parts) j.per_replica.insert(j.per_replica.end(), p.per_replica.begin(), p.per_replica.end());
  j.catalog.validate();
  return j;
}

}  // namespace gs::seismic
