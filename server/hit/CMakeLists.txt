# The HIT: flow over the WebSocket protocol, phases' tasks, completion codes,
# the admin API, and HitApp, which assembles the whole service.
add_library(gda_hit STATIC completion_code.cc worker_pool.cc hit_plan.cc hit_service.cc hit_flow.cc stored_turn.cc
            admin_api.cc agent_registry.cc hit_app.cc address_rate_limiter.cc work_check.cc client_error.cc hit_text.cc)
target_link_libraries(gda_hit PUBLIC gda_http gda_store gda_dialog gda_world gda_util spdlog::spdlog)
