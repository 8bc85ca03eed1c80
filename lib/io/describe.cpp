#include "io/describe.hpp"

#include <H5Opublic.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/schema.hpp"

namespace gs::io {
namespace {

std::string attr_text(const File& f, const std::string& obj, const std::string& a) {
  std::string v;
  try {
    v = f.attr_string(obj, a);
  } catch (...) {
    std::ostringstream s;
    s << std::setprecision(10) << f.attr_double(obj, a);
    v = s.str();
  }
  if (f.has_attr(obj, a + ".unit")) v += " [" + f.attr_string(obj, a + ".unit") + "]";
  if (v.size() > 100) v = v.substr(0, 97) + "...";
  return v;
}

// The identity of an object, so that the walk below survives cycles: a hard link to an
// ancestor group is legal HDF5 (and what a corrupt link often becomes).
std::string object_key(const File& f, const std::string& path) {
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t info;
  if (H5Oget_info_by_name3(f.id(), path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    throw InputError(f.path() + ": " + path + ": cannot identify object (corrupt file?)");
  return std::string(reinterpret_cast<const char*>(&info.token), sizeof info.token);
#else
  H5O_info_t info;
  if (H5Oget_info_by_name(f.id(), path.c_str(), &info, H5P_DEFAULT) < 0)
    throw InputError(f.path() + ": " + path + ": cannot identify object (corrupt file?)");
  return std::to_string(info.addr);
#endif
}

void walk(const File& f, const std::string& group, std::ostream& out, std::set<std::string>& seen) {
  if (group == "/provenance") return;  // printed in full above
  if (!seen.insert(object_key(f, group)).second) {
    out << "  " << group << " (a link to a group listed above)\n";
    return;
  }
  for (const auto& a : f.attrs(group)) {
    if (a.size() > 5 && a.compare(a.size() - 5, 5, ".unit") == 0) continue;
    out << "  " << (group == "/" ? "" : group) << " @" << a << " = " << attr_text(f, group, a) << "\n";
  }
  for (const auto& name : f.list(group)) {
    const std::string path = (group == "/" ? "" : group) + "/" + name;
    if (f.is_dataset(path)) {
      const auto s = f.shape(path);
      std::string shape = "(";
      for (std::size_t i = 0; i < s.size(); ++i) shape += (i ? "," : "") + std::to_string(s[i]);
      shape += s.size() == 1 ? ",)" : ")";
      out << "  " << std::left << std::setw(40) << path << " " << std::setw(14) << shape;
      if (f.has_attr(path, "unit")) out << " [" << f.attr_string(path, "unit") << "]";
      out << "\n";
    } else {
      walk(f, path, out, seen);
    }
  }
}

void stats_line(std::ostream& out, const std::string& label, std::vector<double> v) {
  if (v.empty()) return;
  std::sort(v.begin(), v.end());
  out << "  " << label << ": min " << v.front() << ", median " << v[v.size() / 2] << ", max "
      << v.back() << "\n";
}

void summarise(const File& f, std::ostream& out) {
  out << "summary:\n";
  bool any = false;
  if (f.is_dataset("/particles/radius")) {
    const auto r = f.read_doubles("/particles/radius");
    out << "  particles: " << r.size();
    if (f.is_dataset("/particles/frozen")) {  // granseis.state v2: the rough floor's row
      std::size_t frozen = 0;
      for (auto v : f.read_uint8("/particles/frozen")) frozen += v != 0;
      if (frozen > 0) out << " (" << frozen << " frozen)";
    }
    out << "\n";
    stats_line(out, "radius [m]", r);
    any = true;
  }
  if (f.is_dataset("/contacts/overlap")) {
    stats_line(out, "contact overlap [m]", f.read_doubles("/contacts/overlap"));
    any = true;
  }
  if (f.is_dataset("/series/t")) {
    const auto n = f.shape("/series/t")[0];
    out << "  series samples: " << n << "\n";
    any = true;
  }
  if (f.is_dataset("/events/size")) {
    out << "  events: " << f.shape("/events/size")[0] << "\n";
    any = true;
  }
  if (f.has_attr("/catalog", "events") && f.has_attr("/sizes", "beta")) {
    out << "  statistics of " << f.attr_int("/catalog", "events") << " events: beta = "
        << f.attr_double("/sizes", "beta") << " +- " << f.attr_double("/sizes", "beta_error")
        << " (tables and every fitted number: gs-stats --tables)\n";
    any = true;
  }
  if (f.has_attr("/fit", "delta")) {
    out << "  spectrum: delta = " << f.attr_double("/fit", "delta") << " +- " << f.attr_double("/fit", "delta_se")
        << ", peak at " << f.attr_double("/fit", "peak_frequency") << " Hz\n";
    any = true;
  }
  if (!any) out << "  (no recognised domain data)\n";
}

}  // namespace

void describe(const File& file, std::ostream& out) {
  const std::string schema = schema_of(file);
  out << file.path() << "\n";
  out << "schema: " << (schema.empty() ? "(none: not a granseis file)" : schema);
  if (!schema.empty()) out << " v" << file.attr_int("/", "schema_version");
  out << "\n";
  if (file.exists("/provenance")) {
    out << "provenance:\n";
    for (const char* a : {"tool", "granseis_version", "command_line", "started_utc", "finished_utc"}) {
      if (file.has_attr("/provenance", a)) out << "  " << a << ": " << file.attr_string("/provenance", a) << "\n";
    }
    if (file.has_attr("/provenance", "has_seed") && file.attr_int("/provenance", "has_seed")) {
      out << "  seed: " << static_cast<std::uint64_t>(file.attr_int("/provenance", "seed")) << "\n";
    }
    if (file.is_dataset("/provenance/inputs")) {
      const auto in = file.read_string("/provenance/inputs");
      if (!in.empty()) {
        out << "  inputs:\n";
        std::istringstream lines(in);
        for (std::string l; std::getline(lines, l);) out << "    " << l << "\n";
      }
    }
    if (file.has_attr("/provenance", "resumed")) {
      out << "  resumed:\n";
      std::istringstream lines(file.attr_string("/provenance", "resumed"));
      for (std::string l; std::getline(lines, l);) out << "    " << l << "\n";
    }
  }
  out << "contents:\n";
  std::set<std::string> seen;
  walk(file, "/", out, seen);
  summarise(file, out);
}

}  // namespace gs::io
