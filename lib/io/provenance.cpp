#include "io/provenance.hpp"

#include <openssl/evp.h>
#include <unistd.h>

#include <array>
#include <ctime>
#include <fstream>

#include "core/error.hpp"

#ifndef GRANSEIS_VERSION
#define GRANSEIS_VERSION "unknown"
#endif

namespace gs::io {

std::string granseis_version() { return GRANSEIS_VERSION; }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

static std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=./:,@%") == std::string::npos) {
    return s;
  }
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Provenance Provenance::begin(const std::string& tool, int argc, const char* const* argv) {
  Provenance p;
  p.tool = tool;
  p.version = granseis_version();
  for (int i = 0; i < argc; ++i) p.command_line += (i ? " " : "") + shell_quote(argv[i]);
  p.started_utc = utc_now();
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  try {
    p.binary_sha256 = sha256_file("/proc/self/exe");
  } catch (const Error&) {
    // Not Linux, or no /proc: the version string alone identifies the build.
  }
  return p;
}

void Provenance::add_input(const std::string& path) { inputs.push_back({path, sha256_file(path)}); }

Provenance Provenance::continued(const Provenance& recorded, const Provenance& now) {
  Provenance p = recorded;
  p.version = now.version;
  p.binary_sha256 = now.binary_sha256;
  p.resumed.push_back(utc_now() + "  " + now.command_line);
  return p;
}

std::string sha256_file(const std::string& path) {
  if (::access(path.c_str(), F_OK) != 0) throw InputError(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  std::array<char, 1 << 16> buf;
  while (in) {
    in.read(buf.data(), buf.size());
    EVP_DigestUpdate(ctx, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx, md, &n);
  EVP_MD_CTX_free(ctx);
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < n; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 15];
  }
  return s;
}

void write_provenance(File& file, const Provenance& p) {
  const std::string g = "/provenance";
  file.create_group(g);
  file.set_attr(g, "tool", p.tool);
  file.set_attr(g, "granseis_version", p.version);
  if (!p.binary_sha256.empty()) file.set_attr(g, "binary_sha256", p.binary_sha256);
  file.set_attr(g, "command_line", p.command_line);
  file.set_attr(g, "host", p.host);
  file.set_attr(g, "started_utc", p.started_utc);
  file.set_attr(g, "finished_utc", utc_now());
  file.set_attr(g, "has_seed", static_cast<std::int64_t>(p.has_seed), "1");
  // HDF5 has no unsigned 64-bit attribute in this layer; a seed is stored as its bit pattern.
  file.set_attr(g, "seed", static_cast<std::int64_t>(p.seed), "1");
  if (!file.exists(g + "/config")) file.write_string(g + "/config", p.config_text);
  std::string lines;
  for (const auto& in : p.inputs) lines += in.sha256 + "  " + in.path + "\n";
  if (!file.exists(g + "/inputs")) file.write_string(g + "/inputs", lines);
  if (!p.resumed.empty()) {
    std::string r;
    for (const auto& line : p.resumed) r += line + "\n";
    file.set_attr(g, "resumed", r);
  }
}

static std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!line.empty()) out.push_back(line);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

Provenance read_provenance(const File& file) {
  const std::string g = "/provenance";
  if (!file.exists(g)) throw InputError(file.path() + ": no /provenance");
  Provenance p;
  p.tool = file.attr_string(g, "tool");
  p.version = file.attr_string(g, "granseis_version");
  if (file.has_attr(g, "binary_sha256")) p.binary_sha256 = file.attr_string(g, "binary_sha256");
  p.command_line = file.attr_string(g, "command_line");
  p.host = file.attr_string(g, "host");
  p.started_utc = file.attr_string(g, "started_utc");
  p.has_seed = file.attr_int(g, "has_seed") != 0;
  p.seed = static_cast<std::uint64_t>(file.attr_int(g, "seed"));
  p.config_text = file.read_string(g + "/config");
  for (const auto& line : split_lines(file.read_string(g + "/inputs"))) {
    const std::size_t sep = line.find("  ");
    if (sep == std::string::npos) throw InputError(file.path() + ": /provenance/inputs: malformed line '" + line + "'");
    p.inputs.push_back({line.substr(sep + 2), line.substr(0, sep)});
  }
  if (file.has_attr(g, "resumed")) p.resumed = split_lines(file.attr_string(g, "resumed"));
  return p;
}

}  // namespace gs::io
