#include "smcbench/scenario/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "smcbench/scenario/scenario_schema.hpp"

namespace smcbench {
namespace {

// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Well-formed UTF-8 (no overlong forms, no surrogates) without C0/C1 control characters.
bool is_printable_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = s[i];
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f) return false;
      ++i;
      continue;
    }
    std::size_t extra = 0;
    unsigned code = 0, min = 0;
    if ((c & 0xe0) == 0xc0) extra = 1, code = c & 0x1f, min = 0x80;
    else if ((c & 0xf0) == 0xe0) extra = 2, code = c & 0x0f, min = 0x800;
    else if ((c & 0xf8) == 0xf0) extra = 3, code = c & 0x07, min = 0x10000;
    else return false;
    if (i + extra >= n) return false;
    for (std::size_t k = 1; k <= extra; ++k) {
      if ((s[i + k] & 0xc0) != 0x80) return false;
      code = (code << 6) | (s[i + k] & 0x3f);
    }
    if (code < min || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    if (code >= 0x80 && code <= 0x9f) return false;  // C1 controls
    i += extra + 1;
  }
  return true;
}

}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Where each key path came from: a file line or an override.
class Locator {
 public:
  Locator(std::string source, std::vector<Override> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  void record(const std::string& path, const YAML::Node& node) {
    if (node.IsDefined() && node.Mark().line >= 0) lines_[path] = node.Mark().line + 1;
  }

  // "FILE:LINE: PATH" or "--set P=V: PATH", for an error about `path`.
  std::string where(const std::string& path) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      const std::string& p = it->path;
      if (path == p || path.rfind(p + ".", 0) == 0 || p.rfind(path + ".", 0) == 0) {
        return "--set " + p + "=" + it->value + ": " + path;
      }
    }
    // The nearest recorded line: the key itself, or the closest enclosing key.
    std::string probe = path;
    while (true) {
      const auto it = lines_.find(probe);
      if (it != lines_.end()) return source_ + ":" + std::to_string(it->second) + ": " + path;
      const auto dot = probe.rfind('.');
      if (dot == std::string::npos) break;
      probe.resize(dot);
    }
    return source_ + ": " + path;
  }

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw ScenarioError(where(path) + ": " + message);
  }

 private:
  std::string source_;
  std::vector<Override> overrides_;
  std::map<std::string, int> lines_;
};

// The map being read, with its keys (duplicates rejected) and the keys the schema has used.
struct Frame {
  std::string path;
  std::map<std::string, YAML::Node> entries;
  std::vector<std::string> order;
  std::set<std::string> used;
};

class YamlReader final : public FieldVisitor {
 public:
  YamlReader(const YAML::Node& root, Locator& locator) : locator_(locator) {
    push("", root, "the scenario");
  }

  void finish() { pop(); }

  bool filling() const override { return true; }

  void real(const char* key, double& value, Bound bound) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    value = to_real(node, path(key));
    check_bound(path(key), value, bound);
  }

  void reals(const char* key, double* values, int n, Bound bound) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    const std::string p = path(key);
    if (!node.IsSequence() || static_cast<int>(node.size()) != n) {
      locator_.fail(p, "expected a list of " + std::to_string(n) + " numbers, got " +
                           describe_node(node) +
                           (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    }
    for (int i = 0; i < n; ++i) {
      const std::string element = p + "." + std::to_string(i);
      locator_.record(element, node[i]);
      values[i] = to_real(node[i], element);
      check_bound(element, values[i], bound);
    }
  }

  void integer(const char* key, long long& value, long long min, long long max) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    const std::string p = path(key);
    const double v = to_real(node, p);
    if (!std::isfinite(v) || v != std::floor(v) || v < static_cast<double>(min) ||
        v > static_cast<double>(max)) {
      locator_.fail(p, "expected an integer in [" + std::to_string(min) + ", " +
                           std::to_string(max) + "], got " + describe_node(node));
    }
    value = static_cast<long long>(v);
  }

  void text(const char* key, std::string& value) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsScalar()) locator_.fail(path(key), "expected a string, got " + describe_node(node));
    if (!is_printable_utf8(node.Scalar())) {
      // Text ends up in JSON outputs and one-line messages: it must be valid UTF-8 on one line.
      locator_.fail(path(key), "expected printable UTF-8 text without control characters");
    }
    value = node.Scalar();
  }

  void flag(const char* key, bool& value) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    bool parsed = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, parsed)) {
      locator_.fail(path(key), "expected true or false, got " + describe_node(node));
    }
    value = parsed;
  }

  void choice(const char* key, int& index, const std::vector<std::string>& names) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    const std::string p = path(key);
    if (!node.IsScalar()) locator_.fail(p, "expected one of " + join(names) + ", got " +
                                               describe_node(node));
    const auto it = std::find(names.begin(), names.end(), node.Scalar());
    if (it == names.end()) {
      locator_.fail(p, "unknown value '" + node.Scalar() + "' (expected one of " + join(names) +
                           ")" + did_you_mean(node.Scalar(), names));
    }
    index = static_cast<int>(it - names.begin());
  }

  void section(const char* key, const std::function<void()>& body) override {
    const YAML::Node node = take(key);
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      locator_.fail(path(key), "expected a map, got " + describe_node(node));
    }
    push(path(key), node, path(key));
    body();
    pop();
  }

  void list(const char* key, std::size_t, const std::function<void(std::size_t)>& resize,
            const std::function<void(std::size_t)>& element) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    const std::string p = path(key);
    if (!node.IsSequence()) locator_.fail(p, "expected a list, got " + describe_node(node));
    resize(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string element_path = p + "." + std::to_string(i);
      locator_.record(element_path, node[i]);
      if (!node[i].IsMap()) {
        locator_.fail(element_path, "expected a map, got " + describe_node(node[i]));
      }
      push(element_path, node[i], element_path);
      element(i);
      pop();
    }
  }

  void parameters(const char* key, std::vector<ParameterDistribution>& parameters) override {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    const std::string p = path(key);
    if (!node.IsMap()) locator_.fail(p, "expected a map of dotted paths, got " + describe_node(node));
    push(p, node, p);
    for (const std::string& field_path : frames_.back().order) {
      const YAML::Node spec = take(field_path.c_str());
      const std::string sp = p + "." + field_path;
      if (!spec.IsMap()) locator_.fail(sp, "expected a distribution map, got " + describe_node(spec));
      ParameterDistribution d;
      d.path = field_path;
      push(sp, spec, sp);
      int dist = 0;
      choice("dist", dist, distribution_names());
      d.dist = static_cast<Distribution>(dist);
      const std::pair<const char*, std::vector<double>*> numeric[] = {
          {"low", &d.low},   {"high", &d.high},     {"rel", &d.rel},
          {"mean", &d.mean}, {"std", &d.std},       {"min", &d.min},
          {"max", &d.max},   {"median", &d.median}, {"sigma", &d.sigma}};
      for (const auto& [name, target] : numeric) read_scalar_or_list(name, *target);
      const YAML::Node values = take("values");
      if (values.IsDefined() && !values.IsNull()) {
        if (!values.IsSequence() || values.size() == 0) {
          locator_.fail(path("values"), "expected a non-empty list, got " + describe_node(values));
        }
        for (std::size_t i = 0; i < values.size(); ++i) {
          std::vector<double> row;
          read_scalar_or_list_node(values[i], path("values") + "." + std::to_string(i), row);
          d.values.push_back(row);
        }
      }
      pop();
      parameters.push_back(std::move(d));
    }
    pop();
  }

 private:
  std::string path(const char* key) const {
    const std::string& prefix = frames_.back().path;
    return prefix.empty() ? std::string(key) : prefix + "." + key;
  }

  void push(const std::string& p, const YAML::Node& node, const std::string& what) {
    Frame frame;
    frame.path = p;
    if (node.IsDefined() && node.IsMap()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (!it->first.IsScalar()) locator_.fail(p, "a key of " + what + " is not a string");
        const std::string key = it->first.Scalar();
        const std::string child = p.empty() ? key : p + "." + key;
        if (frame.entries.count(key) != 0) {
          locator_.record(child, it->first);
          locator_.fail(child, "duplicate key '" + key + "'");
        }
        locator_.record(child, it->first);
        frame.entries.emplace(key, it->second);
        frame.order.push_back(key);
      }
    }
    frames_.push_back(std::move(frame));
  }

  void pop() {
    Frame& frame = frames_.back();
    std::vector<std::string> known(frame.used.begin(), frame.used.end());
    for (const auto& key : frame.order) {
      if (frame.used.count(key) == 0) {
        const std::string p = frame.path.empty() ? key : frame.path + "." + key;
        locator_.fail(p, "unknown key '" + key + "'" + did_you_mean(key, known));
      }
    }
    frames_.pop_back();
  }

  // The node of `key` in the current map (undefined when absent); marks the key as known.
  YAML::Node take(const char* key) {
    Frame& frame = frames_.back();
    frame.used.insert(key);
    const auto it = frame.entries.find(key);
    if (it == frame.entries.end()) return YAML::Node(YAML::NodeType::Undefined);
    return it->second;
  }

  double to_real(const YAML::Node& node, const std::string& p) const {
    double v = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
      locator_.fail(p, "expected a number, got " + describe_node(node));
    }
    // yaml-cpp reads "1.8abc" as 1.8 in some versions: insist on the whole scalar.
    const std::string& s = node.Scalar();
    if (s.empty() || (s.find_first_not_of("0123456789+-.eEinfINFaA") != std::string::npos)) {
      locator_.fail(p, "expected a number, got " + describe_node(node));
    }
    return v;
  }

  void check_bound(const std::string& p, double value, Bound bound) const {
    if (!satisfies(value, bound)) {
      locator_.fail(p, std::string("expected ") + describe(bound) + ", got " + format_number(value));
    }
  }

  void read_scalar_or_list(const char* key, std::vector<double>& out) {
    const YAML::Node node = take(key);
    if (!node.IsDefined() || node.IsNull()) return;
    read_scalar_or_list_node(node, path(key), out);
  }

  void read_scalar_or_list_node(const YAML::Node& node, const std::string& p,
                                std::vector<double>& out) {
    locator_.record(p, node);
    out.clear();
    if (node.IsScalar()) {
      out.push_back(to_real(node, p));
    } else if (node.IsSequence() && node.size() > 0) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        out.push_back(to_real(node[i], p + "." + std::to_string(i)));
      }
    } else {
      locator_.fail(p, "expected a number or a list of numbers, got " + describe_node(node));
    }
  }

  Locator& locator_;
  std::vector<Frame> frames_;
};

// Applies one override to the YAML tree, creating maps on the way; list indices must exist.
bool is_index(const std::string& part) {
  return !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
}

// `resolved()` gives the scenario of the tree so far with every default filled in: an override
// of one element of an omitted list (controllers.1.Q.0) starts from the default list.
void apply_override(YAML::Node root, const Override& o, const std::function<YAML::Node()>& resolved) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + o.path + "=" + o.value + ": the value is not YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(o.path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw ScenarioError("--set " + o.path + ": empty component in the path");
    parts.push_back(part);
  }
  // Omitted controllers mean the default pair: make them explicit so they can be overridden.
  if (parts.front() == "controllers" && !root["controllers"]) {
    root["controllers"] = YAML::Load("[{type: csmc, name: csmc}, {type: osmc, name: osmc}]");
  }
  // Keys of sweep.parameters are themselves dotted paths: "sweep.parameters.plant.m2" sets the
  // whole distribution of plant.m2, "sweep.parameters.plant.m2.high" one of its fields.
  if (parts.size() > 2 && parts[0] == "sweep" && parts[1] == "parameters") {
    if (!root["sweep"]) root["sweep"] = YAML::Node(YAML::NodeType::Map);
    YAML::Node sweep = root["sweep"];
    if (!sweep.IsMap()) throw ScenarioError("--set " + o.path + ": sweep is not a map");
    if (!sweep["parameters"]) sweep["parameters"] = YAML::Node(YAML::NodeType::Map);
    YAML::Node parameters = sweep["parameters"];
    if (!parameters.IsMap()) throw ScenarioError("--set " + o.path + ": sweep.parameters is not a map");
    std::string whole = parts[2];
    for (std::size_t j = 3; j < parts.size(); ++j) whole += "." + parts[j];
    const auto dot = whole.rfind('.');
    if (dot != std::string::npos && parameters[whole.substr(0, dot)]) {
      YAML::Node spec = parameters[whole.substr(0, dot)];
      spec[whole.substr(dot + 1)] = value;
    } else {
      parameters[whole] = value;
    }
    return;
  }
  YAML::Node node = root;
  std::size_t i = 0;
  while (i + 1 < parts.size()) {
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(parts[i].c_str(), &end, 10);
      if (*end != '\0' || index < 0 || static_cast<std::size_t>(index) >= node.size()) {
        throw ScenarioError("--set " + o.path + "=" + o.value + ": '" + parts[i] +
                            "' is not an index of a list of " + std::to_string(node.size()));
      }
      node.reset(node[static_cast<std::size_t>(index)]);
      ++i;
      continue;
    }
    if (!node.IsMap() && node.IsDefined() && !node.IsNull()) {
      throw ScenarioError("--set " + o.path + "=" + o.value + ": '" + parts[i - 1] +
                          "' is not a map");
    }
    // A key may itself contain dots (sweep parameter paths): take the longest existing one.
    std::size_t take = 1;
    if (node.IsMap()) {
      for (std::size_t n = parts.size() - i - 1; n > 1; --n) {
        std::string joined = parts[i];
        for (std::size_t j = 1; j < n; ++j) joined += "." + parts[i + j];
        if (node[joined]) {
          take = n;
          break;
        }
      }
    }
    std::string key = parts[i];
    for (std::size_t j = 1; j < take; ++j) key += "." + parts[i + j];
    YAML::Node child = node[key];
    if (!child && is_index(parts[i + take])) {
      YAML::Node full = resolved();
      for (std::size_t j = 0; j < i + take && full.IsDefined(); ++j) {
        if (full.IsSequence()) {
          full.reset(is_index(parts[j]) ? full[std::stoul(parts[j])] : YAML::Node());
        } else if (full.IsMap()) {
          full.reset(full[parts[j]]);
        } else {
          full.reset(YAML::Node());
        }
      }
      if (full.IsDefined() && full.IsSequence()) node[key] = YAML::Clone(full);
      child = node[key];
    }
    if (!child) {
      node[key] = YAML::Node(YAML::NodeType::Map);
      child = node[key];
    }
    node.reset(child);
    i += take;
  }
  if (node.IsSequence()) {
    char* end = nullptr;
    const long index = std::strtol(parts.back().c_str(), &end, 10);
    if (*end != '\0' || index < 0 || static_cast<std::size_t>(index) >= node.size()) {
      throw ScenarioError("--set " + o.path + "=" + o.value + ": '" + parts.back() +
                          "' is not an index of a list of " + std::to_string(node.size()));
    }
    node[static_cast<std::size_t>(index)] = value;
  } else {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw ScenarioError("--set " + o.path + "=" + o.value + ": the parent is not a map");
    }
    node[parts.back()] = value;
  }
}

void check_distribution(const Scenario& s, const ParameterDistribution& d, const Locator& where) {
  const std::string p = "sweep.parameters." + d.path;
  Scenario copy = s;
  const NumericField field = find_numeric_field(copy, d.path);
  if (field.values == nullptr) {
    where.fail(p, "'" + d.path + "' names no numeric scenario field" +
                      did_you_mean(d.path, numeric_field_paths(copy)));
  }
  const int n = field.size;
  auto sized = [&](const char* name, const std::vector<double>& v, bool required) {
    if (v.empty()) {
      if (required) where.fail(p, std::string("distribution '") + distribution_names()[static_cast<int>(d.dist)] + "' needs '" + name + "'");
      return;
    }
    if (v.size() != 1 && static_cast<int>(v.size()) != n) {
      where.fail(p + "." + name, "expected 1 or " + std::to_string(n) + " values, got " +
                                     std::to_string(v.size()));
    }
    for (double x : v) {
      if (!std::isfinite(x)) where.fail(p + "." + name, "expected finite numbers");
    }
  };
  auto at = [](const std::vector<double>& v, int i) { return v.size() == 1 ? v[0] : v[i]; };
  auto forbid = [&](std::initializer_list<std::pair<const char*, const std::vector<double>*>> l) {
    for (const auto& [name, v] : l) {
      if (!v->empty()) where.fail(p + "." + name, std::string("'") + name + "' does not belong to distribution '" + distribution_names()[static_cast<int>(d.dist)] + "'");
    }
  };
  const Bound bound = field.bound;
  auto admissible = [&](double lo, double hi, const std::string& what) {
    // The support [lo, hi] must lie inside the field's admissible range; draws are always
    // finite, so only the lower end matters for the sign constraints.
    bool ok = true;
    switch (bound) {
      case Bound::kFinite: ok = true; break;
      case Bound::kPositive:
      case Bound::kPositiveOrInf: ok = lo > 0.0; break;
      case Bound::kNonNegative: ok = lo >= 0.0; break;
    }
    (void)hi;
    if (!ok) {
      where.fail(p, what + " reaches values outside the admissible range of " + d.path + " (" +
                        describe(bound) + "); bound it with min/max or narrow it");
    }
  };
  if (d.dist != Distribution::kGrid && !d.values.empty()) {
    where.fail(p + ".values", "'values' belongs to distribution 'grid' only");
  }
  if (s.sweep.sampler == Sampler::kGrid && d.dist != Distribution::kGrid) {
    where.fail(p + ".dist", "sampler 'grid' takes only 'grid' distributions");
  }
  switch (d.dist) {
    case Distribution::kUniform: {
      forbid({{"mean", &d.mean}, {"std", &d.std}, {"median", &d.median}, {"sigma", &d.sigma},
              {"min", &d.min}, {"max", &d.max}});
      if (!d.rel.empty()) {
        forbid({{"low", &d.low}, {"high", &d.high}});
        sized("rel", d.rel, true);
        for (int i = 0; i < n; ++i) {
          const double r = at(d.rel, i);
          if (r < 0.0) where.fail(p + ".rel", "expected rel >= 0");
          const double nominal = field.values[i];
          admissible(nominal * (1.0 - r), nominal * (1.0 + r), "uniform rel");
        }
      } else {
        sized("low", d.low, true);
        sized("high", d.high, true);
        for (int i = 0; i < n; ++i) {
          if (at(d.low, i) > at(d.high, i)) where.fail(p, "low must be <= high");
          admissible(at(d.low, i), at(d.high, i), "uniform [low, high]");
        }
      }
      break;
    }
    case Distribution::kNormal: {
      forbid({{"low", &d.low}, {"high", &d.high}, {"rel", &d.rel}, {"median", &d.median},
              {"sigma", &d.sigma}});
      sized("mean", d.mean, true);
      sized("std", d.std, true);
      sized("min", d.min, false);
      sized("max", d.max, false);
      for (int i = 0; i < n; ++i) {
        if (at(d.std, i) < 0.0) where.fail(p + ".std", "expected std >= 0");
        const double lo = d.min.empty() ? -INFINITY : at(d.min, i);
        const double hi = d.max.empty() ? INFINITY : at(d.max, i);
        if (lo >= hi) where.fail(p, "min must be < max");
        if (at(d.std, i) > 0.0) {
          admissible(lo, hi, "normal (unbounded unless min/max are given)");
        } else {
          admissible(at(d.mean, i), at(d.mean, i), "normal with std 0");
        }
      }
      break;
    }
    case Distribution::kLognormal: {
      forbid({{"low", &d.low}, {"high", &d.high}, {"rel", &d.rel}, {"mean", &d.mean},
              {"std", &d.std}, {"min", &d.min}, {"max", &d.max}});
      sized("median", d.median, true);
      sized("sigma", d.sigma, true);
      for (int i = 0; i < n; ++i) {
        if (at(d.median, i) <= 0.0) where.fail(p + ".median", "expected median > 0");
        if (at(d.sigma, i) < 0.0) where.fail(p + ".sigma", "expected sigma >= 0");
      }
      break;
    }
    case Distribution::kGrid: {
      forbid({{"low", &d.low}, {"high", &d.high}, {"rel", &d.rel}, {"mean", &d.mean},
              {"std", &d.std}, {"min", &d.min}, {"max", &d.max}, {"median", &d.median},
              {"sigma", &d.sigma}});
      if (d.values.empty()) where.fail(p, "distribution 'grid' needs 'values'");
      for (std::size_t r = 0; r < d.values.size(); ++r) {
        const auto& row = d.values[r];
        const std::string rp = p + ".values." + std::to_string(r);
        if (row.size() != 1 && static_cast<int>(row.size()) != n) {
          where.fail(rp, "expected 1 or " + std::to_string(n) + " values, got " +
                             std::to_string(row.size()));
        }
        for (double x : row) {
          if (!satisfies(x, bound)) {
            where.fail(rp, std::string("expected ") + describe(bound) + ", got " + format_number(x));
          }
        }
      }
      break;
    }
  }
}

// Cross-field checks of one scenario (what every sampled run must also satisfy).
void validate_structure(const Scenario& s, const Locator& where) {
  const SimulationConfig& sim = s.simulation;
  if (sim.sample_time > sim.horizon) {
    where.fail("simulation.sample_time", "Te = " + format_number(sim.sample_time) +
                                             " s is longer than the horizon " +
                                             format_number(sim.horizon) + " s");
  }
  const double ratio = sim.horizon / sim.sample_time;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    where.fail("simulation.sample_time", "the horizon (" + format_number(sim.horizon) +
                                             " s) is not a whole number of control periods");
  }
  if (ratio > 1e7 || ratio * sim.substeps > 1e9) {
    where.fail("simulation.substeps", "the run would take more than 1e9 integration steps");
  }
  if (sim.steady_state_from >= sim.horizon) {
    where.fail("simulation.steady_state_from", "the steady-state window starts at or after the horizon");
  }
  if (s.controllers.empty()) where.fail("controllers", "a scenario needs at least one controller");
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    const std::string& name = s.controllers[i].name;
    const std::string p = "controllers." + std::to_string(i) + ".name";
    if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos) {
      where.fail(p, "controller names are non-empty and use letters, digits, '_' and '-' only: '" + name + "'");
    }
    if (!names.insert(name).second) where.fail(p, "duplicate controller name '" + name + "'");
  }
}

// A loaded scenario: its structure, and the support of every sweep distribution (a property of
// the design, checked once at load time, not per sampled run).
void validate(const Scenario& s, const Locator& where) {
  validate_structure(s, where);
  for (const auto& d : s.sweep.parameters) check_distribution(s, d, where);
  if (s.sweep.sampler == Sampler::kGrid && !s.sweep.parameters.empty()) {
    // The grid's run count is the product of its axes: bound it before anything is allocated.
    double points = 1.0;
    for (const auto& d : s.sweep.parameters) points *= static_cast<double>(d.values.size());
    if (points > 1e8) {
      char text[160];
      std::snprintf(text, sizeof(text), "the grid has %.4g points (the product of the axes' "
                    "value counts), more than the 1e8 a sweep may have", points);
      where.fail("sweep.parameters", text);
    }
  }
}

class JsonWriter final : public FieldVisitor {
 public:
  explicit JsonWriter(nlohmann::ordered_json& root) { stack_.push_back(&root); }
  bool filling() const override { return false; }
  void real(const char* key, double& value, Bound) override { top()[key] = number(value); }
  void reals(const char* key, double* values, int n, Bound) override {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    for (int i = 0; i < n; ++i) array.push_back(number(values[i]));
    top()[key] = array;
  }
  void integer(const char* key, long long& value, long long, long long) override {
    top()[key] = value;
  }
  void text(const char* key, std::string& value) override { top()[key] = value; }
  void flag(const char* key, bool& value) override { top()[key] = value; }
  void choice(const char* key, int& index, const std::vector<std::string>& names) override {
    top()[key] = names[static_cast<std::size_t>(index)];
  }
  void section(const char* key, const std::function<void()>& body) override {
    nlohmann::ordered_json& child = top()[key] = nlohmann::ordered_json::object();
    stack_.push_back(&child);
    body();
    stack_.pop_back();
  }
  void list(const char* key, std::size_t size, const std::function<void(std::size_t)>&,
            const std::function<void(std::size_t)>& element) override {
    nlohmann::ordered_json& array = top()[key] = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < size; ++i) {
      array.push_back(nlohmann::ordered_json::object());
      stack_.push_back(&array.back());
      element(i);
      stack_.pop_back();
    }
  }
  void parameters(const char* key, std::vector<ParameterDistribution>& parameters) override {
    nlohmann::ordered_json& map = top()[key] = nlohmann::ordered_json::object();
    for (const auto& d : parameters) {
      nlohmann::ordered_json spec = {{"dist", distribution_names()[static_cast<int>(d.dist)]}};
      const std::pair<const char*, const std::vector<double>*> numeric[] = {
          {"low", &d.low},   {"high", &d.high},     {"rel", &d.rel},
          {"mean", &d.mean}, {"std", &d.std},       {"min", &d.min},
          {"max", &d.max},   {"median", &d.median}, {"sigma", &d.sigma}};
      for (const auto& [name, v] : numeric) {
        if (!v->empty()) spec[name] = v->size() == 1 ? nlohmann::ordered_json((*v)[0]) : nlohmann::ordered_json(*v);
      }
      if (!d.values.empty()) spec["values"] = d.values;
      map[d.path] = spec;
    }
  }

 private:
  static nlohmann::ordered_json number(double v) {
    if (std::isfinite(v)) return v;
    // YAML spellings, so that the resolved scenario loads back as a scenario file.
    if (std::isnan(v)) return ".nan";
    return v > 0 ? ".inf" : "-.inf";
  }
  nlohmann::ordered_json& top() { return *stack_.back(); }
  std::vector<nlohmann::ordered_json*> stack_;
};

}  // namespace

Override parse_override(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError("--set " + argument + ": expected PATH=VALUE, e.g. --set plant.m2=1.8");
  }
  return Override{argument.substr(0, eq), argument.substr(eq + 1)};
}

namespace {
// The scenario of a YAML tree: every key read (unknown ones are errors), the rest defaults.
Scenario read_tree(const YAML::Node& root, Locator& locator) {
  Scenario scenario;
  scenario.controllers.clear();
  YamlReader reader(root, locator);
  visit_scenario(reader, scenario);
  reader.finish();
  if (!root["controllers"]) scenario.controllers = default_controllers();
  return scenario;
}
}  // namespace

Scenario load_scenario_text(const std::string& yaml, const std::string& source,
                            const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) +
                        ": YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    if (overrides.empty()) throw ScenarioError(source + ": the scenario file is empty");
    root = YAML::Node(YAML::NodeType::Map);
  }
  if (!root.IsMap()) {
    throw ScenarioError(source + ":" + std::to_string(root.Mark().line + 1) +
                        ": the scenario must be a map of keys, got " + describe_node(root));
  }
  const auto resolved = [&root, &source]() {
    Locator plain(source, {});
    return YAML::Load(scenario_to_json(read_tree(root, plain)).dump());
  };
  for (const Override& o : overrides) apply_override(root, o, resolved);

  Locator locator(source, overrides);
  Scenario scenario = read_tree(root, locator);
  validate(scenario, locator);
  return scenario;
}

Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError(path + ": is a directory, not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot read the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_scenario_text(text.str(), path, overrides);
}

void validate_scenario(const Scenario& scenario, const std::string& context) {
  Locator locator(context, {});
  validate_structure(scenario, locator);
  // Sampled values must also satisfy each field's own bound.
  Scenario copy = scenario;
  for_each_numeric_field(copy, [&](const std::string& p, const NumericField& f) {
    for (int i = 0; i < f.size; ++i) {
      if (!satisfies(f.values[i], f.bound)) {
        throw ScenarioError(context + ": " + p + ": expected " + describe(f.bound) + ", got " +
                            format_number(f.values[i]));
      }
    }
  });
}

nlohmann::ordered_json scenario_to_json(const Scenario& scenario) {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();
  Scenario copy = scenario;
  JsonWriter writer(root);
  visit_scenario(writer, copy);
  return root;
}

}  // namespace smcbench
