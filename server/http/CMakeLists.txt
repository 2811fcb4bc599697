# Beast lives in http_server.cc and websocket_session.cc only; everything else here is plain C++.
add_library(gda_http STATIC http_server.cc websocket_session.cc websocket.cc connection_limits.cc static_files.cc metrics.cc thumbnails.cc)
target_link_libraries(gda_http PUBLIC gda_util Boost::headers Threads::Threads spdlog::spdlog
                      nlohmann_json::nlohmann_json OpenCVParts::OpenCVParts)
