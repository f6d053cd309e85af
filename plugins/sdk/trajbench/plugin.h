/* The trajbench predictor plugin ABI: plain C, versioned, append-only.
 *
 * A plugin is a shared library that exports one function, trajbench_plugin_entry. The host calls
 * it with its own ABI version; the plugin returns a pointer to its function table (or NULL when it
 * cannot serve that host). Everything else goes through the table.
 *
 * Versioning
 *   - TRAJBENCH_PLUGIN_ABI_MAJOR changes only when an existing field changes meaning or position;
 *     the host refuses a plugin whose table reports another major version.
 *   - TRAJBENCH_PLUGIN_ABI_MINOR grows when fields are appended to the end of a struct. Every
 * struct that crosses the boundary starts with `struct_size` (sizeof as the writer compiled it); a
 *     reader uses only the fields that lie within the writer's struct_size, so an older plugin
 * works with a newer host and the reverse.
 *
 * Lifecycle
 *   create(config) -> describe -> predict ... predict -> destroy. `config_json` is a UTF-8 JSON
 *   document (the host passes "{}" when the user gives none); the plugin copies what it needs.
 *
 * Ownership and lifetimes
 *   - Every pointer the host passes (scene, request, output buffer, config) is owned by the host
 * and valid only for the duration of the call; the plugin must not keep it.
 *   - Input arrays are read-only. The output buffer is host-allocated with the capacity it states;
 *     the plugin writes inside it and sets the shape fields it wrote.
 *   - Strings the plugin returns (info strings, error messages) are owned by the plugin. Info
 * strings stay valid until destroy; an error message stays valid until the next call on the same
 *     instance (for create: until the next call to create on the same thread).
 *
 * Errors
 *   Every call returns a trajbench_status code; on anything but TRAJBENCH_OK it sets *error_message
 *   to a NUL-terminated explanation (or NULL). No C++ exception, longjmp or abort may leave a call:
 *   plugin.hpp catches everything for C++ plugins. A host in process isolation survives a plugin
 *   that breaks this rule; a host running the plugin in its own process does not.
 *
 * Threading
 *   create and destroy are never called concurrently with any other call on the same instance.
 *   predict is called concurrently on one instance only when describe reported thread_safe != 0;
 *   otherwise the host serialises calls per instance or creates one instance per thread. Different
 *   instances are independent.
 *
 * Units and frames
 *   Positions in metres in the scene's map frame, velocities in m/s, headings in radians, time in
 *   seconds relative to the current step (t = 0). History step i (0 <= i < num_history_steps) is at
 *   t = (i - num_history_steps + 1) dt; output step j (0 <= j < horizon_steps) is at t = (j + 1)
 * dt.
 */
#ifndef TRAJBENCH_PLUGIN_H_
#define TRAJBENCH_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TRAJBENCH_PLUGIN_ABI_MAJOR 1
#define TRAJBENCH_PLUGIN_ABI_MINOR 0

/* The name of the exported entry symbol. */
#define TRAJBENCH_PLUGIN_ENTRY_SYMBOL "trajbench_plugin_entry"

typedef int32_t trajbench_status;
#define TRAJBENCH_OK 0
#define TRAJBENCH_INVALID_ARGUMENT 1 /* bad config or an input the plugin cannot handle */
#define TRAJBENCH_UNSUPPORTED 2      /* a task, horizon or mode count the plugin does not serve */
#define TRAJBENCH_OUT_OF_MEMORY 3
#define TRAJBENCH_INTERNAL 4 /* anything else */

/* Tasks, as bits of trajbench_plugin_info.supported_tasks. */
#define TRAJBENCH_TASK_MARGINAL 1u /* one target agent, K modes with probabilities */
#define TRAJBENCH_TASK_JOINT 2u /* the target agents together, K scene modes with probabilities */
#define TRAJBENCH_TASK_SIM_AGENTS 4u /* every output agent, R rollouts, no probabilities */

/* Agent types (trajbench_scene_input.agent_types). */
#define TRAJBENCH_AGENT_VEHICLE 0
#define TRAJBENCH_AGENT_PEDESTRIAN 1
#define TRAJBENCH_AGENT_CYCLIST 2
#define TRAJBENCH_AGENT_MOTORCYCLIST 3
#define TRAJBENCH_AGENT_BUS 4
#define TRAJBENCH_AGENT_OTHER 5
#define TRAJBENCH_AGENT_UNKNOWN 6
#define TRAJBENCH_AGENT_STATIC 7

/* Map element types (trajbench_scene_input.map_types). The protocol sends lanes and crosswalks. */
#define TRAJBENCH_MAP_VEHICLE_LANE 0
#define TRAJBENCH_MAP_BIKE_LANE 1
#define TRAJBENCH_MAP_BUS_LANE 2
#define TRAJBENCH_MAP_CROSSWALK 3

/* Source datasets (trajbench_scene_input.source_dataset). */
#define TRAJBENCH_DATASET_ARGOVERSE2 0
#define TRAJBENCH_DATASET_WAYMO 1

/* What a plugin says about itself. Strings are plugin-owned and live until destroy. */
typedef struct trajbench_plugin_info {
  uint32_t struct_size;
  const char* name;         /* short identifier, e.g. "constant_velocity" */
  const char* version;      /* free text, e.g. "1.2.0" */
  int64_t parameter_count;  /* learned parameters (0 for a rule-based model) */
  uint32_t supported_tasks; /* TRAJBENCH_TASK_* bits */
  int32_t num_modes;   /* modes it produces for marginal / joint (it accepts fewer requested) */
  int32_t thread_safe; /* non-zero: predict may run concurrently on one instance */
} trajbench_plugin_info;

/* A read-only view of one homogenized scene input (structure of arrays). Arrays indexed by agent a
 * and history step t are agent-major: element (a, t) of a 2-vector array is at [(a * H + t) * 2],
 * of a scalar array at [a * H + t], with H = num_history_steps. Values at invalid steps are
 * unspecified. Nothing about the future of the scene is in here. */
typedef struct trajbench_scene_input {
  uint32_t struct_size;
  const char* scene_id; /* NUL-terminated */
  int32_t source_dataset;
  double dt; /* seconds between steps */
  int32_t num_agents;
  int32_t num_history_steps;  /* H; the last one is the current step (t = 0) */
  const double* positions;    /* num_agents * H * 2: x, y */
  const double* velocities;   /* num_agents * H * 2: vx, vy */
  const double* headings;     /* num_agents * H */
  const uint8_t* valid;       /* num_agents * H: 1 valid, 0 not */
  const int32_t* agent_types; /* num_agents: TRAJBENCH_AGENT_* */
  const int64_t* agent_ids;   /* num_agents: the dataset's track ids (unique in the scene) */
  /* The tracked history polynomial of each agent: a Bernstein curve of degree
   * history_curve_degree over time s in [s0, s1] (seconds), control points (x, y). */
  int32_t history_curve_degree;         /* 5 */
  const uint8_t* history_curve_present; /* num_agents: 0 when the agent has no curve */
  const double* history_curve_interval; /* num_agents * 2: s0, s1 */
  const double* history_control_points; /* num_agents * (degree + 1) * 2 */
  /* The agents to predict (marginal: one; joint: all targets), as agent indices. */
  int32_t num_targets;
  const int32_t* target_agents;
  /* Map elements: polylines of points (x, y); element e has points
   * [map_point_offsets[e], map_point_offsets[e + 1]) of map_points. */
  int32_t num_map_elements;
  const int64_t* map_ids;           /* num_map_elements */
  const int32_t* map_types;         /* num_map_elements: TRAJBENCH_MAP_* */
  const int32_t* map_point_offsets; /* num_map_elements + 1 */
  const double* map_points;         /* map_point_offsets[num_map_elements] * 2 */
  /* Polynomial form of the map: element e has pieces [map_piece_offsets[e],
   * map_piece_offsets[e + 1]), piece p a Bernstein curve of degree map_piece_degree over the
   * element's arc length s in [s0, s1] (metres). */
  int32_t map_piece_degree;               /* 3 */
  const int32_t* map_piece_offsets;       /* num_map_elements + 1 */
  const double* map_piece_intervals;      /* pieces * 2: s0, s1 */
  const double* map_piece_control_points; /* pieces * (degree + 1) * 2 */
} trajbench_scene_input;

/* What the host asks for. */
typedef struct trajbench_predict_request {
  uint32_t struct_size;
  uint32_t task;         /* one TRAJBENCH_TASK_* bit */
  int32_t horizon_steps; /* output steps */
  double dt;             /* seconds between output steps (the scene's dt) */
  int32_t num_modes;     /* modes (marginal, joint) or rollouts (sim agents) requested */
  int32_t num_output_agents;
  const int32_t* output_agents; /* agent indices, in output slot order */
  uint64_t seed;                /* for stochastic plugins: same seed and scene, same output */
} trajbench_predict_request;

/* The host-allocated output. The plugin fills trajectories and probabilities and sets the three
 * shape fields to what it wrote: num_agents and num_steps must equal the request, num_modes must be
 * in [1, mode_capacity] (marginal, joint: fewer modes than requested are allowed; sim agents:
 * exactly the rollouts requested). Trajectory (m, a, j) is at
 * [((m * agent_capacity + a) * step_capacity + j) * 3]: x, y, heading. Probabilities: one per
 * mode, non-negative, summing to 1 (ignored for sim agents). Every written value must be finite. */
typedef struct trajbench_prediction_buffer {
  uint32_t struct_size;
  int32_t mode_capacity;  /* set by the host */
  int32_t agent_capacity; /* set by the host: the request's num_output_agents */
  int32_t step_capacity;  /* set by the host: the request's horizon_steps */
  double* trajectories;   /* mode_capacity * agent_capacity * step_capacity * 3 */
  double* probabilities;  /* mode_capacity */
  int32_t num_modes;      /* set by the plugin */
  int32_t num_agents;     /* set by the plugin */
  int32_t num_steps;      /* set by the plugin */
} trajbench_prediction_buffer;

typedef struct trajbench_plugin trajbench_plugin; /* opaque plugin state */

typedef struct trajbench_plugin_api {
  uint32_t struct_size;
  uint32_t abi_major; /* the TRAJBENCH_PLUGIN_ABI_MAJOR the plugin was built with */
  uint32_t abi_minor;
  trajbench_status (*create)(const char* config_json, trajbench_plugin** plugin,
                             const char** error_message);
  trajbench_status (*describe)(trajbench_plugin* plugin, trajbench_plugin_info* info,
                               const char** error_message);
  trajbench_status (*predict)(trajbench_plugin* plugin, const trajbench_scene_input* scene,
                              const trajbench_predict_request* request,
                              trajbench_prediction_buffer* output, const char** error_message);
  void (*destroy)(trajbench_plugin* plugin); /* NULL is allowed */
} trajbench_plugin_api;

/* The entry symbol (TRAJBENCH_PLUGIN_ENTRY_SYMBOL). Returns the plugin's table, which must stay
 * valid while the library is loaded, or NULL when the plugin cannot serve a host of that ABI
 * version. Must be cheap and have no side effects. */
typedef const trajbench_plugin_api* (*trajbench_plugin_entry_fn)(uint32_t host_abi_major,
                                                                 uint32_t host_abi_minor);

#ifdef __cplusplus
}
#endif

#endif /* TRAJBENCH_PLUGIN_H_ */
