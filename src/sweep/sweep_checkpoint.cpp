#include "smcbench/sweep/sweep_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "smcbench/scenario/scenario_loader.hpp"
#include "smcbench/sweep/parameter_sampler.hpp"

namespace smcbench {
namespace {

constexpr const char* kFormat = "smcbench-sweep-checkpoint-1";

std::string number(double v) {
  if (std::isnan(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

}  // namespace

std::string scenario_hash(const Scenario& scenario) {
  const std::string text = scenario_to_json(scenario).dump();
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string checkpoint_to_text(const SweepResult& result, const Scenario& scenario) {
  const std::string hash = scenario_hash(scenario);
  // One run per line, so a file cut short by a crash fails to parse instead of losing runs
  // silently; the closing "end" line proves completeness.
  std::string out = std::string("{\"format\": \"") + kFormat + "\", \"scenario_hash\": \"" + hash +
                    "\", \"scenario\": " + scenario_to_json(scenario).dump() +
                    ", \"runs\": " + std::to_string(result.runs.size()) + ", \"controllers\": " +
                    std::to_string(result.controllers.size()) + ", \"done\": [\n";
  bool first = true;
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    if (!result.done[i]) continue;
    out += first ? "" : ",\n";
    first = false;
    out += "[" + std::to_string(i);
    for (const ControllerOutcome& o : result.runs[i].outcomes) {
      out += ", [" + std::to_string(static_cast<int>(o.status)) + ", " +
             number(o.diverged_at);
      for (double m : o.metrics) out += ", " + number(m);
      out += "]";
    }
    out += "]";
  }
  out += "\n], \"end\": true}\n";
  return out;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {
nlohmann::json parse_checkpoint(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(path + ": not a complete checkpoint (truncated or corrupt)");
  }
  if (!j.is_object() || j.value("format", "") != kFormat || !j.value("end", false)) {
    throw std::runtime_error(path + ": not an smcbench sweep checkpoint");
  }
  return j;
}
}  // namespace

Scenario checkpoint_scenario(const std::string& text, const std::string& source) {
  const nlohmann::json j = parse_checkpoint(text, source);
  try {
    return load_scenario_text(j.at("scenario").dump(), source + " (scenario)");
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": its scenario does not load: " + e.what());
  }
}

void merge_checkpoint(const std::string& text, const std::string& path, const Scenario& scenario,
                      SweepResult& into) {
  const nlohmann::json j = parse_checkpoint(text, path);
  if (j["scenario_hash"] != scenario_hash(scenario)) {
    throw std::runtime_error(path + ": written for another scenario, seed or run count (hash " +
                             j["scenario_hash"].get<std::string>() + ", expected " +
                             scenario_hash(scenario) + ")");
  }
  const std::size_t runs = j["runs"].get<std::size_t>();
  const std::size_t controllers = j["controllers"].get<std::size_t>();
  if (runs != into.runs.size() || controllers != into.controllers.size()) {
    throw std::runtime_error(path + ": run or controller count does not match");
  }
  const ParameterSampler sampler(scenario);
  for (const auto& row : j["done"]) {
    const std::size_t i = row.at(0).get<std::size_t>();
    if (i >= runs || row.size() != controllers + 1) {
      throw std::runtime_error(path + ": malformed run entry");
    }
    SweepRun run;
    run.parameters = sampler.sample(static_cast<std::int64_t>(i));
    for (std::size_t c = 0; c < controllers; ++c) {
      const auto& o = row.at(c + 1);
      if (o.size() != 2 + kMetricCount) throw std::runtime_error(path + ": malformed outcome");
      ControllerOutcome outcome;
      const int status = o[0].get<int>();
      if (status < 0 || status > static_cast<int>(RunStatus::kFailed)) {
        throw std::runtime_error(path + ": malformed outcome status");
      }
      outcome.status = static_cast<RunStatus>(status);
      outcome.diverged_at = o[1].is_null() ? 0.0 : o[1].get<double>();
      for (std::size_t m = 0; m < kMetricCount; ++m) {
        outcome.metrics[m] = o[2 + m].is_null() ? NAN : o[2 + m].get<double>();
      }
      run.outcomes.push_back(outcome);
    }
    into.runs[i] = std::move(run);
    into.done[i] = 1;
  }
}

}  // namespace smcbench
