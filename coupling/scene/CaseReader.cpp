#include "coupling/scene/CaseReader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace ballast::coupling {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream s(key);
  std::string p;
  while (std::getline(s, p, '.')) parts.push_back(p);
  return parts;
}

std::string show(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string()) s << '"' << n.value_or<std::string>("") << '"';
  else if (auto* t = n.as_table()) s << "{table of " << t->size() << " keys}";
  else n.visit([&](auto&& v) { s << v; });
  return s.str();
}

// Collect the dotted keys of every leaf value (arrays count as leaves).
void leaves(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto* sub = v.as_table()) leaves(*sub, key, out);
    else out.push_back(key);
  }
}
}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool okLo = loOpen ? v > lo : v >= lo;
  const bool okHi = hiOpen ? v < hi : v <= hi;
  return okLo && okHi;
}
std::string Range::str() const {
  std::string s = loOpen ? "(" : "[";
  s += fmt(lo) + ", " + (hi >= 1e300 ? std::string("inf") : fmt(hi));
  s += (hiOpen || hi >= 1e300) ? ")" : "]";
  return s;
}
Range closed(double lo, double hi) { return {lo, hi}; }
Range positive(double hi) { return {0.0, hi, true, false}; }
Range nonNegative(double hi) { return {0.0, hi}; }

CaseReader CaseReader::fromString(const std::string& text, const std::vector<std::string>& overrides,
                                  const std::string& source) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw CaseError(s.str());
  }
  CaseReader r(std::move(t), source);
  for (const auto& o : overrides) r.applyOverride(o);
  return r;
}

CaseReader CaseReader::fromFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path + ": cannot open the case file");
  std::ostringstream s;
  s << in.rdbuf();
  return fromString(s.str(), overrides, path);
}

void CaseReader::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("--set " + assignment + ": expected section.key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed.insert("v", value);  // not a TOML value: take it as a string
  }
  const auto parts = split(key);
  toml::table* t = &table_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    auto* sub = (*t)[parts[k]].as_table();
    if (!sub) {
      if (t->contains(parts[k])) throw CaseError("--set " + key + ": " + parts[k] + " is not a section");
      t->insert(parts[k], toml::table{});
      sub = (*t)[parts[k]].as_table();
    }
    t = sub;
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
}

const toml::node* CaseReader::find(const std::string& key) const {
  return table_.at_path(key).node();
}

bool CaseReader::has(const std::string& key) const { return find(key) != nullptr; }
bool CaseReader::hasSection(const std::string& section) const {
  const auto* n = find(section);
  return n && n->is_table();
}

void CaseReader::fail(const std::string& key, const std::string& what) const {
  throw CaseError(source_ + ": " + key + " " + what);
}

void CaseReader::record(const std::string& key, toml::node&& value) {
  read_.insert(key);
  const auto parts = split(key);
  toml::table* t = &resolved_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (!(*t)[parts[k]].as_table()) t->insert_or_assign(parts[k], toml::table{});
    t = (*t)[parts[k]].as_table();
  }
  t->insert_or_assign(parts.back(), std::move(value));
}

double CaseReader::number(const std::string& key, Range r, std::optional<double> fallback) {
  const auto* n = find(key);
  double v;
  if (!n) {
    if (!fallback) fail(key, "is missing (a number in " + r.str() + ")");
    v = *fallback;
  } else if (auto x = n->value_exact<double>()) {
    v = *x;
  } else if (auto i = n->value_exact<int64_t>()) {
    v = double(*i);
  } else {
    fail(key, "= " + show(*n) + " must be a number in " + r.str());
  }
  if (!r.contains(v)) fail(key, "= " + fmt(v) + " is out of range " + r.str());
  record(key, toml::value<double>(v));
  return v;
}

long long CaseReader::integer(const std::string& key, long long lo, long long hi, std::optional<long long> fallback) {
  const auto* n = find(key);
  long long v;
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) {
    if (!fallback) fail(key, "is missing (an integer in " + range + ")");
    v = *fallback;
  } else if (auto i = n->value_exact<int64_t>()) {
    v = *i;
  } else {
    fail(key, "= " + show(*n) + " must be an integer in " + range);
  }
  if (v < lo || v > hi) fail(key, "= " + std::to_string(v) + " is out of range " + range);
  record(key, toml::value<int64_t>(v));
  return v;
}

bool CaseReader::boolean(const std::string& key, std::optional<bool> fallback) {
  const auto* n = find(key);
  bool v;
  if (!n) {
    if (!fallback) fail(key, "is missing (true or false)");
    v = *fallback;
  } else if (auto b = n->value_exact<bool>()) {
    v = *b;
  } else {
    fail(key, "= " + show(*n) + " must be true or false");
  }
  record(key, toml::value<bool>(v));
  return v;
}

std::string CaseReader::text(const std::string& key, std::optional<std::string> fallback) {
  const auto* n = find(key);
  std::string v;
  if (!n) {
    if (!fallback) fail(key, "is missing (a string)");
    v = *fallback;
  } else if (auto s = n->value_exact<std::string>()) {
    v = *s;
  } else {
    fail(key, "= " + show(*n) + " must be a string");
  }
  record(key, toml::value<std::string>(v));
  return v;
}

std::string CaseReader::path(const std::string& key) {
  std::filesystem::path p = text(key);
  if (p.is_relative() && std::filesystem::exists(source_)) p = std::filesystem::absolute(std::filesystem::path(source_).parent_path() / p);
  record(key, toml::value<std::string>(p.string()));
  return p.string();
}

std::string CaseReader::choice(const std::string& key, std::initializer_list<const char*> options,
                               std::optional<std::string> fallback) {
  std::string allowed;
  for (const char* o : options) allowed += std::string(allowed.empty() ? "" : ", ") + "\"" + o + "\"";
  const auto* n = find(key);
  std::string v;
  if (!n) {
    if (!fallback) fail(key, "is missing (one of " + allowed + ")");
    v = *fallback;
  } else if (auto s = n->value_exact<std::string>()) {
    v = *s;
  } else {
    fail(key, "= " + show(*n) + " must be one of " + allowed);
  }
  bool ok = false;
  for (const char* o : options) ok |= (v == o);
  if (!ok) fail(key, "= \"" + v + "\" is not one of " + allowed);
  record(key, toml::value<std::string>(v));
  return v;
}

std::array<double, 3> CaseReader::vector3(const std::string& key, Range r, std::optional<std::array<double, 3>> fallback) {
  const auto* n = find(key);
  std::array<double, 3> v{};
  const std::string what = "must be an array of 3 numbers in " + r.str();
  if (!n) {
    if (!fallback) fail(key, "is missing (" + what.substr(8) + ")");
    v = *fallback;
  } else {
    const auto* a = n->as_array();
    if (!a || a->size() != 3) fail(key, "= " + show(*n) + " " + what);
    for (int k = 0; k < 3; ++k) {
      const auto& e = *a->get(std::size_t(k));
      if (auto x = e.value_exact<double>()) v[k] = *x;
      else if (auto i = e.value_exact<int64_t>()) v[k] = double(*i);
      else fail(key, "= " + show(*n) + " " + what);
    }
  }
  for (int k = 0; k < 3; ++k)
    if (!r.contains(v[k])) fail(key, "[" + std::to_string(k) + "] = " + fmt(v[k]) + " is out of range " + r.str());
  record(key, toml::array{v[0], v[1], v[2]});
  return v;
}

std::array<bool, 3> CaseReader::bool3(const std::string& key, std::optional<std::array<bool, 3>> fallback) {
  const auto* n = find(key);
  std::array<bool, 3> v{};
  if (!n) {
    if (!fallback) fail(key, "is missing (an array of 3 booleans)");
    v = *fallback;
  } else {
    const auto* a = n->as_array();
    if (!a || a->size() != 3) fail(key, "= " + show(*n) + " must be an array of 3 booleans");
    for (int k = 0; k < 3; ++k) {
      auto b = a->get(std::size_t(k))->value_exact<bool>();
      if (!b) fail(key, "= " + show(*n) + " must be an array of 3 booleans");
      v[k] = *b;
    }
  }
  record(key, toml::array{v[0], v[1], v[2]});
  return v;
}

void CaseReader::finish() const {
  std::vector<std::string> all;
  leaves(table_, "", all);
  std::string unknown;
  for (const auto& k : all)
    if (!read_.count(k)) unknown += (unknown.empty() ? "" : ", ") + k;
  if (!unknown.empty()) throw CaseError(source_ + ": unknown key(s): " + unknown + " (see docs/case-files.md)");
}

std::string CaseReader::resolved() const {
  std::ostringstream s;
  s << resolved_;
  return s.str();
}

}  // namespace ballast::coupling
