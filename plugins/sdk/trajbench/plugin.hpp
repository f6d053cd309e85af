// Header-only C++ helper for writing a trajbench plugin (plugin.h): a plugin is a class derived
// from trajbench::plugin::Predictor, constructed from the config JSON string, and exported with
//
//   TRAJBENCH_EXPORT_PLUGIN(MyPredictor)
//
// in exactly one source file of the library. The helper implements the C table: it catches every
// exception (Error keeps its code, std::bad_alloc becomes TRAJBENCH_OUT_OF_MEMORY, anything else
// TRAJBENCH_INTERNAL with what() as the message), keeps error messages alive until the next call
// on the instance as plugin.h requires, and serialises nothing: a predictor that reports
// thread_safe must make Predict safe itself. Scene, Request and Output are thin views over the
// C structs, valid only during the call.
#ifndef TRAJBENCH_PLUGIN_HPP_
#define TRAJBENCH_PLUGIN_HPP_

#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "trajbench/plugin.h"

namespace trajbench::plugin {

// Throw to return a specific status with a message.
class Error : public std::runtime_error {
 public:
  Error(trajbench_status code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  trajbench_status code() const { return code_; }

 private:
  trajbench_status code_;
};

struct Info {
  std::string name;
  std::string version;
  int64_t parameter_count = 0;
  uint32_t supported_tasks = 0;  // TRAJBENCH_TASK_* bits
  int num_modes = 1;
  bool thread_safe = false;
};

// Read-only accessors over a trajbench_scene_input (agent a, history step t, map element e).
class Scene {
 public:
  explicit Scene(const trajbench_scene_input& scene) : s_(scene) {}

  std::string_view id() const { return s_.scene_id; }
  int source_dataset() const { return s_.source_dataset; }
  double dt() const { return s_.dt; }
  int num_agents() const { return s_.num_agents; }
  int num_history_steps() const { return s_.num_history_steps; }
  int current_step() const { return s_.num_history_steps - 1; }

  double x(int a, int t) const { return s_.positions[Index2(a, t)]; }
  double y(int a, int t) const { return s_.positions[Index2(a, t) + 1]; }
  double vx(int a, int t) const { return s_.velocities[Index2(a, t)]; }
  double vy(int a, int t) const { return s_.velocities[Index2(a, t) + 1]; }
  double heading(int a, int t) const { return s_.headings[Index1(a, t)]; }
  bool valid(int a, int t) const { return s_.valid[Index1(a, t)] != 0; }
  int type(int a) const { return s_.agent_types[a]; }
  int64_t agent_id(int a) const { return s_.agent_ids[a]; }

  int history_curve_degree() const { return s_.history_curve_degree; }
  bool has_history_curve(int a) const { return s_.history_curve_present[a] != 0; }
  double history_curve_s0(int a) const { return s_.history_curve_interval[2 * a]; }
  double history_curve_s1(int a) const { return s_.history_curve_interval[2 * a + 1]; }
  // (degree + 1) control points of agent a as x0, y0, x1, y1, ...
  const double* history_control_points(int a) const {
    return s_.history_control_points + static_cast<size_t>(a) * (s_.history_curve_degree + 1) * 2;
  }

  std::span<const int32_t> targets() const {
    return {s_.target_agents, static_cast<size_t>(s_.num_targets)};
  }

  int num_map_elements() const { return s_.num_map_elements; }
  int64_t map_id(int e) const { return s_.map_ids[e]; }
  int map_type(int e) const { return s_.map_types[e]; }
  int map_num_points(int e) const { return s_.map_point_offsets[e + 1] - s_.map_point_offsets[e]; }
  double map_x(int e, int i) const { return s_.map_points[2 * (s_.map_point_offsets[e] + i)]; }
  double map_y(int e, int i) const { return s_.map_points[2 * (s_.map_point_offsets[e] + i) + 1]; }
  int map_piece_degree() const { return s_.map_piece_degree; }
  int map_num_pieces(int e) const { return s_.map_piece_offsets[e + 1] - s_.map_piece_offsets[e]; }
  // Piece i of element e: its interval and its (degree + 1) control points as x0, y0, ...
  double map_piece_s0(int e, int i) const { return s_.map_piece_intervals[2 * Piece(e, i)]; }
  double map_piece_s1(int e, int i) const { return s_.map_piece_intervals[2 * Piece(e, i) + 1]; }
  const double* map_piece_control_points(int e, int i) const {
    return s_.map_piece_control_points + Piece(e, i) * (s_.map_piece_degree + 1) * 2;
  }

  const trajbench_scene_input& raw() const { return s_; }

 private:
  size_t Index1(int a, int t) const {
    return static_cast<size_t>(a) * static_cast<size_t>(s_.num_history_steps) +
           static_cast<size_t>(t);
  }
  size_t Index2(int a, int t) const { return 2 * Index1(a, t); }
  size_t Piece(int e, int i) const { return static_cast<size_t>(s_.map_piece_offsets[e] + i); }

  const trajbench_scene_input& s_;
};

class Request {
 public:
  explicit Request(const trajbench_predict_request& request) : r_(request) {}

  uint32_t task() const { return r_.task; }
  int horizon_steps() const { return r_.horizon_steps; }
  double dt() const { return r_.dt; }
  int num_modes() const { return r_.num_modes; }
  std::span<const int32_t> output_agents() const {
    return {r_.output_agents, static_cast<size_t>(r_.num_output_agents)};
  }
  uint64_t seed() const { return r_.seed; }

  const trajbench_predict_request& raw() const { return r_; }

 private:
  const trajbench_predict_request& r_;
};

// The output buffer. Starts with the requested shape: num_modes = min(requested, capacity),
// num_agents and num_steps = the capacities; SetNumModes writes fewer modes.
class Output {
 public:
  explicit Output(trajbench_prediction_buffer& buffer, const Request& request) : b_(buffer) {
    const int requested = request.num_modes();
    b_.num_modes = requested < b_.mode_capacity ? requested : b_.mode_capacity;
    b_.num_agents = b_.agent_capacity;
    b_.num_steps = b_.step_capacity;
  }

  int num_modes() const { return b_.num_modes; }
  int num_agents() const { return b_.agent_capacity; }
  int num_steps() const { return b_.step_capacity; }
  int mode_capacity() const { return b_.mode_capacity; }

  // Throws Error(TRAJBENCH_INVALID_ARGUMENT) outside [1, mode_capacity].
  void SetNumModes(int num_modes) {
    if (num_modes < 1 || num_modes > b_.mode_capacity) {
      throw Error(TRAJBENCH_INVALID_ARGUMENT, "num_modes " + std::to_string(num_modes) +
                                                  " outside [1, " +
                                                  std::to_string(b_.mode_capacity) + "]");
    }
    b_.num_modes = num_modes;
  }

  // Output slot `slot` of mode `mode` at output step `step` (indices unchecked).
  void Set(int mode, int slot, int step, double x, double y, double heading) {
    double* p = b_.trajectories + Offset(mode, slot, step);
    p[0] = x;
    p[1] = y;
    p[2] = heading;
  }
  void SetProbability(int mode, double probability) { b_.probabilities[mode] = probability; }

  trajbench_prediction_buffer& raw() { return b_; }

 private:
  size_t Offset(int mode, int slot, int step) const {
    return ((static_cast<size_t>(mode) * static_cast<size_t>(b_.agent_capacity) +
             static_cast<size_t>(slot)) *
                static_cast<size_t>(b_.step_capacity) +
            static_cast<size_t>(step)) *
           3;
  }

  trajbench_prediction_buffer& b_;
};

class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual Info Describe() const = 0;
  virtual void Predict(const Scene& scene, const Request& request, Output& output) = 0;
};

namespace internal {

struct Instance {
  std::unique_ptr<Predictor> predictor;
  Info info;
  std::string error;
};

// Runs `body`; on an exception stores its message in *storage and returns its status.
template <typename Body>
trajbench_status Guard(std::string* storage, const char** error_message, Body&& body) noexcept {
  trajbench_status code = TRAJBENCH_INTERNAL;
  try {
    body();
    return TRAJBENCH_OK;
  } catch (const Error& e) {
    code = e.code();
    try {
      *storage = e.what();
    } catch (...) {
      storage->clear();
    }
  } catch (const std::bad_alloc&) {
    code = TRAJBENCH_OUT_OF_MEMORY;
    storage->clear();
  } catch (const std::exception& e) {
    try {
      *storage = e.what();
    } catch (...) {
      storage->clear();
    }
  } catch (...) {
    storage->clear();
  }
  if (error_message != nullptr) {
    *error_message = storage->empty()
                         ? (code == TRAJBENCH_OUT_OF_MEMORY ? "out of memory" : "unknown exception")
                         : storage->c_str();
  }
  return code;
}

template <typename T>
struct Api {
  static trajbench_status Create(const char* config_json, trajbench_plugin** plugin,
                                 const char** error_message) noexcept {
    thread_local std::string create_error;
    if (plugin == nullptr) return TRAJBENCH_INVALID_ARGUMENT;
    *plugin = nullptr;
    return Guard(&create_error, error_message, [&] {
      auto instance = std::make_unique<Instance>();
      instance->predictor = std::make_unique<T>(std::string(config_json ? config_json : "{}"));
      instance->info = instance->predictor->Describe();
      *plugin = reinterpret_cast<trajbench_plugin*>(instance.release());
    });
  }

  static trajbench_status Describe(trajbench_plugin* plugin, trajbench_plugin_info* info,
                                   const char** error_message) noexcept {
    Instance* instance = reinterpret_cast<Instance*>(plugin);
    if (instance == nullptr || info == nullptr) return TRAJBENCH_INVALID_ARGUMENT;
    return Guard(&instance->error, error_message, [&] {
      trajbench_plugin_info out{};
      out.struct_size = sizeof(trajbench_plugin_info);
      out.name = instance->info.name.c_str();
      out.version = instance->info.version.c_str();
      out.parameter_count = instance->info.parameter_count;
      out.supported_tasks = instance->info.supported_tasks;
      out.num_modes = instance->info.num_modes;
      out.thread_safe = instance->info.thread_safe ? 1 : 0;
      // Write no more than the host's struct holds (an older host knows fewer fields).
      const uint32_t size =
          info->struct_size < out.struct_size ? info->struct_size : out.struct_size;
      out.struct_size = size;
      std::memcpy(info, &out, size);
    });
  }

  static trajbench_status Predict(trajbench_plugin* plugin, const trajbench_scene_input* scene,
                                  const trajbench_predict_request* request,
                                  trajbench_prediction_buffer* output,
                                  const char** error_message) noexcept {
    Instance* instance = reinterpret_cast<Instance*>(plugin);
    if (instance == nullptr || scene == nullptr || request == nullptr || output == nullptr) {
      return TRAJBENCH_INVALID_ARGUMENT;
    }
    return Guard(&instance->error, error_message, [&] {
      const Scene scene_view(*scene);
      const Request request_view(*request);
      Output output_view(*output, request_view);
      instance->predictor->Predict(scene_view, request_view, output_view);
    });
  }

  static void Destroy(trajbench_plugin* plugin) noexcept {
    try {
      delete reinterpret_cast<Instance*>(plugin);
    } catch (...) {
    }
  }

  static const trajbench_plugin_api* Table() noexcept {
    static const trajbench_plugin_api table = {sizeof(trajbench_plugin_api),
                                               TRAJBENCH_PLUGIN_ABI_MAJOR,
                                               TRAJBENCH_PLUGIN_ABI_MINOR,
                                               &Create,
                                               &Describe,
                                               &Predict,
                                               &Destroy};
    return &table;
  }
};

}  // namespace internal
}  // namespace trajbench::plugin

// Exports `Class` (derived from trajbench::plugin::Predictor, constructible from the config JSON as
// a std::string) as this library's plugin. The host checks the version handshake.
#define TRAJBENCH_EXPORT_PLUGIN(Class)                                          \
  extern "C" __attribute__((visibility("default"))) const trajbench_plugin_api* \
  trajbench_plugin_entry(uint32_t host_abi_major, uint32_t host_abi_minor) {    \
    (void)host_abi_major;                                                       \
    (void)host_abi_minor;                                                       \
    return ::trajbench::plugin::internal::Api<Class>::Table();                  \
  }

#endif  // TRAJBENCH_PLUGIN_HPP_
