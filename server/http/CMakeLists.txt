# Beast lives in http_server.cc only; everything else here is plain C++.
add_library(gda_http STATIC http_server.cc static_files.cc)
target_link_libraries(gda_http PUBLIC gda_util Boost::headers Threads::Threads spdlog::spdlog)
