// Test support for the baseline plugins: loading a plugin library with dlopen, building a
// trajbench_scene_input by hand from owned storage, and a host-side output buffer.
#ifndef TRAJBENCH_TESTS_UNIT_PLUGINS_PLUGIN_TEST_SUPPORT_H_
#define TRAJBENCH_TESTS_UNIT_PLUGINS_PLUGIN_TEST_SUPPORT_H_

#include <dlfcn.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "trajbench/plugin.h"

namespace trajbench::plugin_test {

// One loaded library and one plugin instance created from `config_json`.
class LoadedPlugin {
 public:
  LoadedPlugin(const char* path, const char* config_json) {
    handle_ = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) {
      error_ = dlerror();
      return;
    }
    auto entry =
        reinterpret_cast<trajbench_plugin_entry_fn>(dlsym(handle_, TRAJBENCH_PLUGIN_ENTRY_SYMBOL));
    if (entry == nullptr) {
      error_ = "no entry symbol";
      return;
    }
    api_ = entry(TRAJBENCH_PLUGIN_ABI_MAJOR, TRAJBENCH_PLUGIN_ABI_MINOR);
    if (api_ == nullptr) {
      error_ = "entry returned NULL";
      return;
    }
    const char* message = nullptr;
    create_status_ = api_->create(config_json, &instance_, &message);
    if (create_status_ != TRAJBENCH_OK) error_ = message ? message : "create failed";
  }
  ~LoadedPlugin() {
    if (api_ != nullptr && instance_ != nullptr) api_->destroy(instance_);
    if (handle_ != nullptr) dlclose(handle_);
  }
  LoadedPlugin(const LoadedPlugin&) = delete;
  LoadedPlugin& operator=(const LoadedPlugin&) = delete;

  bool ok() const { return instance_ != nullptr; }
  const std::string& error() const { return error_; }
  trajbench_status create_status() const { return create_status_; }
  const trajbench_plugin_api* api() const { return api_; }
  trajbench_plugin* instance() const { return instance_; }

  trajbench_plugin_info Describe() const {
    trajbench_plugin_info info{};
    info.struct_size = sizeof(info);
    const char* message = nullptr;
    api_->describe(instance_, &info, &message);
    return info;
  }

 private:
  void* handle_ = nullptr;
  const trajbench_plugin_api* api_ = nullptr;
  trajbench_plugin* instance_ = nullptr;
  trajbench_status create_status_ = TRAJBENCH_INTERNAL;
  std::string error_;
};

struct TestAgent {
  int64_t id = 0;
  int type = TRAJBENCH_AGENT_VEHICLE;
  std::vector<Eigen::Vector2d> positions;
  std::vector<Eigen::Vector2d> velocities;
  std::vector<double> headings;
  std::vector<uint8_t> valid;
  bool has_curve = false;
  double curve_s0 = 0.0;
  double curve_s1 = 0.0;
  std::vector<Eigen::Vector2d> control_points;  // degree + 1 = 6 when has_curve
};

// A hand-built scene; view() flattens it (the view points into this object's storage).
class TestScene {
 public:
  TestScene(int history_steps, double dt) : history_steps_(history_steps), dt_(dt) {}

  double time(int step) const { return (step - history_steps_ + 1) * dt_; }

  // An agent moving at constant `velocity` that is at `current` at t = 0, valid at every step,
  // heading along the velocity. Returns its index.
  int AddMovingAgent(int type, const Eigen::Vector2d& current, const Eigen::Vector2d& velocity) {
    TestAgent agent;
    agent.id = 100 + static_cast<int64_t>(agents.size());
    agent.type = type;
    for (int step = 0; step < history_steps_; ++step) {
      agent.positions.push_back(current + velocity * time(step));
      agent.velocities.push_back(velocity);
      agent.headings.push_back(std::atan2(velocity.y(), velocity.x()));
      agent.valid.push_back(1);
    }
    agents.push_back(agent);
    return static_cast<int>(agents.size()) - 1;
  }

  void AddMapElement(int type, const std::vector<Eigen::Vector2d>& points) {
    map_types_.push_back(type);
    map_elements_.push_back(points);
  }

  const trajbench_scene_input& view() {
    const size_t n = agents.size();
    const size_t h = history_steps_;
    positions_.assign(n * h * 2, 0.0);
    velocities_.assign(n * h * 2, 0.0);
    headings_.assign(n * h, 0.0);
    valid_.assign(n * h, 0);
    types_.clear();
    ids_.clear();
    curve_present_.clear();
    curve_interval_.clear();
    control_points_.clear();
    for (size_t a = 0; a < n; ++a) {
      const TestAgent& agent = agents[a];
      for (size_t t = 0; t < h; ++t) {
        positions_[(a * h + t) * 2] = agent.positions[t].x();
        positions_[(a * h + t) * 2 + 1] = agent.positions[t].y();
        velocities_[(a * h + t) * 2] = agent.velocities[t].x();
        velocities_[(a * h + t) * 2 + 1] = agent.velocities[t].y();
        headings_[a * h + t] = agent.headings[t];
        valid_[a * h + t] = agent.valid[t];
      }
      types_.push_back(agent.type);
      ids_.push_back(agent.id);
      curve_present_.push_back(agent.has_curve ? 1 : 0);
      curve_interval_.push_back(agent.curve_s0);
      curve_interval_.push_back(agent.curve_s1);
      for (int i = 0; i <= kCurveDegree; ++i) {
        const bool have = agent.has_curve && i < static_cast<int>(agent.control_points.size());
        control_points_.push_back(have ? agent.control_points[i].x() : 0.0);
        control_points_.push_back(have ? agent.control_points[i].y() : 0.0);
      }
    }
    map_ids_.clear();
    map_offsets_ = {0};
    map_points_.clear();
    for (size_t e = 0; e < map_elements_.size(); ++e) {
      map_ids_.push_back(1000 + static_cast<int64_t>(e));
      for (const Eigen::Vector2d& p : map_elements_[e]) {
        map_points_.push_back(p.x());
        map_points_.push_back(p.y());
      }
      map_offsets_.push_back(map_offsets_.back() + static_cast<int32_t>(map_elements_[e].size()));
    }
    piece_offsets_.assign(map_elements_.size() + 1, 0);

    view_ = trajbench_scene_input{};
    view_.struct_size = sizeof(view_);
    view_.scene_id = id.c_str();
    view_.source_dataset = TRAJBENCH_DATASET_ARGOVERSE2;
    view_.dt = dt_;
    view_.num_agents = static_cast<int32_t>(n);
    view_.num_history_steps = history_steps_;
    view_.positions = positions_.data();
    view_.velocities = velocities_.data();
    view_.headings = headings_.data();
    view_.valid = valid_.data();
    view_.agent_types = types_.data();
    view_.agent_ids = ids_.data();
    view_.history_curve_degree = kCurveDegree;
    view_.history_curve_present = curve_present_.data();
    view_.history_curve_interval = curve_interval_.data();
    view_.history_control_points = control_points_.data();
    view_.num_targets = static_cast<int32_t>(targets.size());
    view_.target_agents = targets.data();
    view_.num_map_elements = static_cast<int32_t>(map_elements_.size());
    view_.map_ids = map_ids_.data();
    view_.map_types = map_types_.data();
    view_.map_point_offsets = map_offsets_.data();
    view_.map_points = map_points_.data();
    view_.map_piece_degree = 3;
    view_.map_piece_offsets = piece_offsets_.data();
    view_.map_piece_intervals = nullptr;
    view_.map_piece_control_points = nullptr;
    return view_;
  }

  static constexpr int kCurveDegree = 5;
  std::string id = "test-scene";
  std::vector<TestAgent> agents;
  std::vector<int32_t> targets;

 private:
  int history_steps_;
  double dt_;
  std::vector<std::vector<Eigen::Vector2d>> map_elements_;
  std::vector<int32_t> map_types_;
  std::vector<double> positions_, velocities_, headings_, curve_interval_, control_points_,
      map_points_;
  std::vector<uint8_t> valid_, curve_present_;
  std::vector<int32_t> types_, map_offsets_, piece_offsets_;
  std::vector<int64_t> ids_, map_ids_;
  trajbench_scene_input view_{};
};

// A request plus the host-allocated buffer sized for it.
class Call {
 public:
  Call(uint32_t task, int horizon_steps, double dt, int num_modes,
       const std::vector<int32_t>& output_agents, uint64_t seed = 0)
      : agents_(output_agents) {
    request_.struct_size = sizeof(request_);
    request_.task = task;
    request_.horizon_steps = horizon_steps;
    request_.dt = dt;
    request_.num_modes = num_modes;
    request_.num_output_agents = static_cast<int32_t>(agents_.size());
    request_.output_agents = agents_.data();
    request_.seed = seed;
    const size_t capacity = static_cast<size_t>(num_modes > 0 ? num_modes : 1);
    trajectories_.assign(capacity * agents_.size() * horizon_steps * 3, 0.0);
    probabilities_.assign(capacity, 0.0);
    buffer_.struct_size = sizeof(buffer_);
    buffer_.mode_capacity = static_cast<int32_t>(capacity);
    buffer_.agent_capacity = static_cast<int32_t>(agents_.size());
    buffer_.step_capacity = horizon_steps;
    buffer_.trajectories = trajectories_.data();
    buffer_.probabilities = probabilities_.data();
  }

  trajbench_status Run(const LoadedPlugin& plugin, const trajbench_scene_input& scene) {
    const char* message = nullptr;
    const trajbench_status status =
        plugin.api()->predict(plugin.instance(), &scene, &request_, &buffer_, &message);
    message_ = message ? message : "";
    return status;
  }

  const std::string& message() const { return message_; }
  const trajbench_prediction_buffer& buffer() const { return buffer_; }
  int num_modes() const { return buffer_.num_modes; }
  double probability(int mode) const { return probabilities_[mode]; }
  const double* At(int mode, int slot, int step) const {
    return &trajectories_[((static_cast<size_t>(mode) * buffer_.agent_capacity + slot) *
                               buffer_.step_capacity +
                           step) *
                          3];
  }
  Eigen::Vector2d Position(int mode, int slot, int step) const {
    return {At(mode, slot, step)[0], At(mode, slot, step)[1]};
  }
  double Heading(int mode, int slot, int step) const { return At(mode, slot, step)[2]; }

  bool AllWrittenFinite() const {
    for (int m = 0; m < buffer_.num_modes; ++m) {
      for (int a = 0; a < buffer_.num_agents; ++a) {
        for (int j = 0; j < buffer_.num_steps; ++j) {
          for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(At(m, a, j)[c])) return false;
          }
        }
      }
    }
    return true;
  }

 private:
  std::vector<int32_t> agents_;
  trajbench_predict_request request_{};
  std::vector<double> trajectories_;
  std::vector<double> probabilities_;
  trajbench_prediction_buffer buffer_{};
  std::string message_;
};

}  // namespace trajbench::plugin_test

#endif  // TRAJBENCH_TESTS_UNIT_PLUGINS_PLUGIN_TEST_SUPPORT_H_
