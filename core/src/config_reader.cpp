#include "granary/core/config_reader.hpp"

#include <cmath>
#include <sstream>

namespace granary::core {

namespace {

// A limit as docs/limits.md writes it: 1000, 0.001 or 1e+07.
std::string shown_limit(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

MapReader::MapReader(const std::string& file, const YAML::Node& node, const std::string& path)
    : file_(file), node_(node), path_(path) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    fail_at(node_, path_.empty() ? "(top level)" : path_, "expected a map of fields, got " + shown(node_));
  }
}

std::string MapReader::field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool MapReader::has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }

YAML::Node MapReader::node(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

void MapReader::fail(const std::string& key, const std::string& expected) const {
  YAML::Node at = has(key) ? node_[key] : node_;
  fail_at(at, field(key), expected);
}

void MapReader::fail_at(const YAML::Node& at, const std::string& field, const std::string& expected) const {
  const int line = at && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  throw ConfigError(file_, line, field, expected);
}

double MapReader::number(const std::string& key, double fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  double value = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value) || !std::isfinite(value)) {
    fail(key, "expected a finite number, got " + shown(n));
  }
  return value;
}

double MapReader::positive(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  // The value as the file wrote it ("-0.1", not std::to_string's "-0.100000").
  if (!(v > 0.0)) fail(key, "expected a positive number, got " + (has(key) ? shown(node_[key]) : std::to_string(v)));
  return v;
}

double MapReader::positive(const std::string& key, double fallback, double max_value) {
  const double v = positive(key, fallback);
  if (v > max_value) {
    fail(key, "expected a positive number of at most " + shown_limit(max_value) + " (docs/limits.md), got " +
                  shown(node_[key]));
  }
  return v;
}

double MapReader::non_negative(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  if (!(v >= 0.0))
    fail(key, "expected a non-negative number, got " + (has(key) ? shown(node_[key]) : std::to_string(v)));
  return v;
}

int MapReader::integer(const std::string& key, int fallback, int min_value) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  long long value = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, value) || value < min_value || value > 2147483647LL) {
    fail(key, "expected an integer >= " + std::to_string(min_value) + ", got " + shown(n));
  }
  return static_cast<int>(value);
}

int MapReader::integer(const std::string& key, int fallback, int min_value, int max_value) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  long long value = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, value) || value < min_value || value > max_value) {
    fail(key, "expected an integer in [" + std::to_string(min_value) + ", " + std::to_string(max_value) + "], got " +
                  shown(n));
  }
  return static_cast<int>(value);
}

double MapReader::number(const std::string& key, double fallback, double lo, double hi, const std::string& expected) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) || v < lo || v > hi) {
    fail(key, "expected " + expected + ", got " + shown(n));
  }
  return v;
}

std::vector<double> MapReader::numbers(const std::string& key, std::size_t size) {
  const YAML::Node n = node(key);
  const std::string expected =
      size ? "expected a list of " + std::to_string(size) + " numbers" : "expected a non-empty list of numbers";
  if (!n.IsSequence() || n.size() == 0 || (size && n.size() != size)) fail(key, expected + ", got " + shown(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v)) {
      fail_at(n[i], field(key) + "[" + std::to_string(i) + "]", "expected a finite number, got " + shown(n[i]));
    }
    out.push_back(v);
  }
  return out;
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value)) {
    fail(key, "expected true or false, got " + shown(n));
  }
  return value;
}

std::string MapReader::text(const std::string& key, const std::string& fallback) {
  const YAML::Node n = node(key);
  if (!n) return fallback;
  if (!n.IsScalar() || n.Scalar().empty()) fail(key, "expected a non-empty string, got " + shown(n));
  return n.Scalar();
}

namespace {

template <int N>
Eigen::Matrix<double, N, 1> read_vector(MapReader& r, const std::string& key,
                                        const Eigen::Matrix<double, N, 1>& fallback) {
  const YAML::Node n = r.node(key);
  if (!n) return fallback;
  const std::string expected = "expected a list of " + std::to_string(N) + " numbers";
  if (!n.IsSequence() || n.size() != static_cast<std::size_t>(N)) r.fail(key, expected + ", got " + shown(n));
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    double x = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], x) || !std::isfinite(x)) {
      r.fail(key, expected + ", got " + shown(n[i]) + " at position " + std::to_string(i));
    }
    v[i] = x;
  }
  return v;
}

}  // namespace

Eigen::Vector3d MapReader::vec3(const std::string& key, const Eigen::Vector3d& fallback) {
  return read_vector<3>(*this, key, fallback);
}

Eigen::Vector2d MapReader::vec2(const std::string& key, const Eigen::Vector2d& fallback) {
  return read_vector<2>(*this, key, fallback);
}

void MapReader::reject_unknown() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (read_.count(key) == 0) fail_at(kv.first, field(key), "is not a known field");
  }
}

MapReader child_map(MapReader& parent, const std::string& key) {
  return MapReader(parent.file(), parent.node(key), parent.field(key));
}

}  // namespace granary::core
