find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # libssl-dev: SHA-256, HMAC-SHA256, RAND_bytes
add_library(gda_util STATIC strings.cc crypto.cc)
target_link_libraries(gda_util PUBLIC spdlog::spdlog PRIVATE OpenSSL::Crypto)
