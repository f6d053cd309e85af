add_subdirectory(metrics)
add_subdirectory(predictor)
add_subdirectory(plugin_host)
add_subdirectory(eval)
