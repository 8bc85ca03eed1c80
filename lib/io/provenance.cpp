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
  return p;
}

void Provenance::add_input(const std::string& path) { inputs.push_back({path, sha256_file(path)}); }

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
}

}  // namespace gs::io
