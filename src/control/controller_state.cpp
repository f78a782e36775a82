#include "smcbench/control/controller_state.hpp"

#include <stdexcept>

namespace smcbench {
namespace {

class Saver final : public StateVisitor {
 public:
  explicit Saver(ControllerState& s) : s_(s) {}
  void reals(const char* name, double* values, int size, StateRole role) override {
    for (int i = 0; i < size; ++i) {
      s_.values.push_back(values[i]);
      s_.names.push_back(size == 1 ? std::string(name) : name + ("." + std::to_string(i)));
      s_.dynamic.push_back(role == StateRole::kDynamic);
      s_.constant.push_back(role == StateRole::kConstant);
    }
  }
  void flag(const char* name, bool& value) override {
    s_.values.push_back(value ? 1.0 : 0.0);
    s_.names.emplace_back(name);
    s_.dynamic.push_back(false);
    s_.constant.push_back(false);
  }

 private:
  ControllerState& s_;
};

class Restorer final : public StateVisitor {
 public:
  explicit Restorer(const std::vector<double>& v) : v_(v) {}
  void reals(const char* /*name*/, double* values, int size, StateRole /*role*/) override {
    for (int i = 0; i < size; ++i) values[i] = next();
  }
  void flag(const char* /*name*/, bool& value) override { value = next() != 0.0; }
  std::size_t used() const { return i_; }

 private:
  double next() {
    if (i_ >= v_.size()) throw std::invalid_argument("restore_controller_state: too few values");
    return v_[i_++];
  }
  const std::vector<double>& v_;
  std::size_t i_ = 0;
};

}  // namespace

ControllerState save_controller_state(Controller& controller) {
  ControllerState s;
  Saver saver(s);
  controller.visit_state(saver);
  return s;
}

void restore_controller_state(Controller& controller, const std::vector<double>& values) {
  Restorer restorer(values);
  controller.visit_state(restorer);
  if (restorer.used() != values.size()) {
    throw std::invalid_argument("restore_controller_state: " + std::to_string(values.size()) +
                                " values for a state of " + std::to_string(restorer.used()));
  }
}

}  // namespace smcbench
