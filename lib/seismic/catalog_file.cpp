#include "seismic/catalog_file.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/schemas.hpp"
#include "seismic/threshold_rule.hpp"

namespace gs::seismic {

void write_catalog(io::File& file, const std::string& group, const Catalog& c) {
  file.write(group + "/onset", c.onset, "s");
  file.write(group + "/duration", c.duration, "s");
  file.write(group + "/size", c.size, "J");
  file.write(group + "/peak", c.peak, "W");
  file.write(group + "/replica", c.replica, "1");
  file.set_attr(group, "count", static_cast<std::int64_t>(c.count()), "1");
}

void write_catalog_summary(io::File& f, const CatalogSummary& s) {
  f.set_attr("/events", "threshold", s.threshold, "W");
  f.set_attr("/events", "threshold_rule", s.rule);
  f.set_attr("/events", "threshold_paper", kPaperThreshold, "W");
  f.set_attr("/events", "paper_active_fraction", s.paper_active_fraction, "1");
  if (!s.per_replica.empty()) f.write("/threshold/per_replica", s.per_replica, "W");
  f.set_attr("/events", "censored_dropped", s.censored_dropped, "1");
  f.set_attr("/events", "samples", s.samples, "1");
  f.set_attr("/events", "replicas", s.replicas, "1");
  f.set_attr("/events", "span", s.span, "s");
  f.set_attr("/events", "active_time", s.active_time, "s");
  f.set_attr("/events", "active_fraction", s.active_fraction(), "1");
  f.set_attr("/events", "bridge_power", s.bridge_power, "W");
}

CatalogSummary read_catalog_summary(const io::File& f) {
  auto missing = [&](const char* attr) {
    return InputError(f.path() + ": /events@" + attr + " is missing (written by an older gs-events?)");
  };
  auto real = [&](const char* attr) {
    if (!f.has_attr("/events", attr)) throw missing(attr);
    return f.attr_double("/events", attr);
  };
  auto whole = [&](const char* attr) {
    if (!f.has_attr("/events", attr)) throw missing(attr);
    return f.attr_int("/events", attr);
  };
  CatalogSummary s;
  s.threshold = real("threshold");
  if (f.has_attr("/events", "threshold_rule")) s.rule = f.attr_string("/events", "threshold_rule");
  s.replicas = whole("replicas");
  s.samples = whole("samples");
  s.censored_dropped = whole("censored_dropped");
  s.span = real("span");
  s.active_time = real("active_time");
  s.paper_active_fraction = real("paper_active_fraction");
  // Catalogs from before the bridge option cut every event at Udot_c alone: 0 is what they did.
  if (f.has_attr("/events", "bridge_power")) s.bridge_power = f.attr_double("/events", "bridge_power");
  if (f.exists("/threshold/per_replica"))
    s.per_replica = f.read_doubles("/threshold/per_replica", static_cast<long long>(s.replicas));
  return s;
}

Catalog read_catalog(const io::File& file, const std::string& group) {
  Catalog c;
  c.onset = file.read_doubles(group + "/onset");
  const auto n = static_cast<long long>(c.onset.size());
  c.duration = file.read_doubles(group + "/duration", n);
  c.size = file.read_doubles(group + "/size", n);
  c.peak = file.read_doubles(group + "/peak", n);
  c.replica = file.read_int32(group + "/replica", n);
  for (const char* col : {"onset", "duration"})
    if (file.unit(group + "/" + col) != "s") throw InputError(file.path() + ": " + group + "/" + col + ": unit is not s");
  if (file.unit(group + "/size") != "J") throw InputError(file.path() + ": " + group + "/size: unit is not J");
  try {
    c.validate();
  } catch (const InputError& e) {
    throw InputError(file.path() + ": " + group + ": " + e.what());
  }
  return c;
}

Catalog load_catalog(const std::string& path) {
  const auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kCatalogSchema);
  return read_catalog(f);
}

void write_shuffles(io::File& file, const std::vector<Catalog>& shuffles) {
  write_shuffles(file, EnsembleView(shuffles));
}

void write_shuffles(io::File& file, const Ensemble& shuffles) {
  if (shuffles.size() == 0) throw UsageError("no shuffles to write");
  const std::size_t K = shuffles.size();
  std::size_t n = 0;
  shuffles.for_each([&](std::size_t k, const Catalog& s) {
    tick("shuffles", k, K);
    if (k == 0) {
      n = s.count();
      file.create_matrix("/shuffles/onset", K, n, "s");
      file.create_matrix("/shuffles/duration", K, n, "s");
      file.create_matrix("/shuffles/size", K, n, "J");
      file.create_matrix("/shuffles/peak", K, n, "W");
      file.write("/shuffles/replica", s.replica, "1");
    } else if (s.count() != n) {
      throw UsageError("write_shuffles: shuffle " + std::to_string(k) + " has " + std::to_string(s.count()) +
                       " events, shuffle 0 has " + std::to_string(n));
    }
    file.write_matrix_row("/shuffles/onset", k, s.onset);
    file.write_matrix_row("/shuffles/duration", k, s.duration);
    file.write_matrix_row("/shuffles/size", k, s.size);
    file.write_matrix_row("/shuffles/peak", k, s.peak);
  });
  file.set_attr("/shuffles", "count", static_cast<std::int64_t>(K), "1");
  file.set_attr("/shuffles", "model", null_model_name(shuffles.model()));
  file.set_attr("/shuffles", "block", shuffles.block(), "s");
}

NullModel shuffles_model(const io::File& file) {
  if (!file.has_attr("/shuffles", "model")) return NullModel::paper;  // v1: the paper's shuffle
  const std::string name = file.attr_string("/shuffles", "model");
  try {
    return parse_null_model(name);
  } catch (const UsageError&) {
    throw InputError(file.path() + ": /shuffles@model: '" + name + "' is not paper or whole_event");
  }
}

std::vector<Catalog> load_shuffles(const std::string& path) {
  const auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kShufflesSchema);
  std::size_t K = 0, rows = 0;
  const auto replica = f.read_int32("/shuffles/replica");
  const auto n = static_cast<long long>(replica.size());
  const auto onset = f.read_matrix("/shuffles/onset", n, &K);
  auto read_k = [&](const char* name) {
    auto m = f.read_matrix(name, n, &rows);
    if (rows != K) throw InputError(path + ": " + name + ": has " + std::to_string(rows) +
                                    " shuffles, /shuffles/onset has " + std::to_string(K));
    return m;
  };
  const auto duration = read_k("/shuffles/duration");
  const auto size = read_k("/shuffles/size");
  const auto peak = read_k("/shuffles/peak");
  std::vector<Catalog> out(K);
  for (std::size_t k = 0; k < K; ++k) {
    auto row = [&](const std::vector<double>& m) {
      return std::vector<double>(m.begin() + static_cast<long>(k * replica.size()),
                                 m.begin() + static_cast<long>((k + 1) * replica.size()));
    };
    out[k].onset = row(onset);
    out[k].duration = row(duration);
    out[k].size = row(size);
    out[k].peak = row(peak);
    out[k].replica = replica;
    out[k].validate();
  }
  return out;
}

namespace {
io::File open_shuffles(const std::string& path) {
  auto f = io::File::open(path, io::Mode::read);
  io::require_schema(f, io::kShufflesSchema);
  return f;
}
}  // namespace

ShufflesFile::ShufflesFile(const std::string& path) : path_(path), file_(open_shuffles(path)) {
  replica_ = file_.read_int32("/shuffles/replica");
  model_ = shuffles_model(file_);
  if (file_.has_attr("/shuffles", "block")) {
    block_ = file_.attr_double("/shuffles", "block");
    if (!(std::isfinite(block_) && block_ >= 0))
      throw InputError(path + ": /shuffles@block = " + std::to_string(block_) + " is not a length >= 0 [s]");
  }
  const auto n = static_cast<long long>(replica_.size());
  std::size_t rows = 0;
  bool first = true;
  for (const char* name : {"/shuffles/onset", "/shuffles/duration", "/shuffles/size", "/shuffles/peak"}) {
    const auto shape = file_.shape(name);
    if (shape.size() != 2 || static_cast<long long>(shape[1]) != n) {
      // read_matrix's own message for a wrong rank or column count
      (void)file_.read_matrix(name, n, &rows);
    }
    if (first) {
      k_ = shape[0];
      first = false;
    } else if (shape[0] != k_) {
      throw InputError(path + ": " + name + ": has " + std::to_string(shape[0]) +
                       " shuffles, /shuffles/onset has " + std::to_string(k_));
    }
  }
}

Catalog ShufflesFile::member(std::size_t k) const {
  if (k >= k_)
    throw UsageError(path_ + ": member " + std::to_string(k) + " asked, the file holds " +
                     std::to_string(k_) + " shuffles");
  Catalog c;
  try {
    c.onset = file_.read_matrix_row("/shuffles/onset", k);
    c.duration = file_.read_matrix_row("/shuffles/duration", k);
    c.size = file_.read_matrix_row("/shuffles/size", k);
    c.peak = file_.read_matrix_row("/shuffles/peak", k);
    c.replica = replica_;
    c.validate();
  } catch (const InputError& e) {
    const std::string what = e.what();
    // io errors already start with the file's name
    throw ShufflesFileError(what.rfind(path_, 0) == 0 ? what
                                                       : path_ + ": /shuffles member " + std::to_string(k) + ": " + what);
  }
  return c;
}

void ShufflesFile::for_each(const Visitor& visit) const {
  for (std::size_t k = 0; k < k_; ++k) {
    tick("shuffled members", k, k_);
    visit(k, member(k));
  }
}

void ShufflesFile::for_each_owned(const OwningVisitor& visit) const {
  for (std::size_t k = 0; k < k_; ++k) {
    tick("shuffled members", k, k_);
    visit(k, member(k));
  }
}

}  // namespace gs::seismic
