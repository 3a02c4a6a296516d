#pragma once
// Reads a case file (TOML) key by key. Every read names the full key ("lattice.dx_m"), its type
// and its allowed range, so that a bad value stops with a message saying all three. Keys the
// scene never asked for are errors too (finish()), so a typo cannot silently fall back to a
// default. Overrides from the command line ("lattice.dx_m=0.01") are applied before reading.
#include <array>
#include <initializer_list>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace ballast::coupling {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A closed or open numeric interval, printed as "[0, 1)" in messages.
struct Range {
  double lo, hi;
  bool loOpen = false, hiOpen = false;
  bool contains(double v) const;
  std::string str() const;
};
Range closed(double lo, double hi);
Range positive(double hi = 1e300);  // (0, hi]
Range nonNegative(double hi = 1e300);

class CaseReader {
 public:
  static CaseReader fromFile(const std::string& path, const std::vector<std::string>& overrides = {});
  static CaseReader fromString(const std::string& text, const std::vector<std::string>& overrides = {},
                               const std::string& source = "case");

  double number(const std::string& key, Range r, std::optional<double> fallback = std::nullopt);
  long long integer(const std::string& key, long long lo, long long hi, std::optional<long long> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string choice(const std::string& key, std::initializer_list<const char*> options,
                     std::optional<std::string> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  // A file path; a relative one is taken relative to the case file's folder.
  std::string path(const std::string& key);
  std::array<double, 3> vector3(const std::string& key, Range r, std::optional<std::array<double, 3>> fallback = std::nullopt);
  std::array<bool, 3> bool3(const std::string& key, std::optional<std::array<bool, 3>> fallback = std::nullopt);
  bool has(const std::string& key) const;
  bool hasSection(const std::string& section) const;

  // Throws CaseError listing every key in the file that no read asked for.
  void finish() const;
  // The case after overrides and with every default that was used filled in, as TOML text.
  std::string resolved() const;
  const std::string& source() const { return source_; }

 private:
  CaseReader(toml::table t, std::string source) : table_(std::move(t)), source_(std::move(source)) {}
  const toml::node* find(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  void record(const std::string& key, toml::node&& value);
  void applyOverride(const std::string& assignment);

  toml::table table_;
  toml::table resolved_;
  std::string source_;
  std::set<std::string> read_;
};

}  // namespace ballast::coupling
