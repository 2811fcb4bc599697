// Thumbnails serves the object photos (data/ispy32/images/oidx_N.jpg) scaled
// down with OpenCV to a few fixed widths, JPEG-encoded once and cached in
// memory with an ETag; answers 304 to a matching If-None-Match. Only names of
// the form oidx_<0..99>.jpg are served, so no other path can be reached.
// Thread-safe (the cache has its own mutex).
#ifndef GDA_SERVER_HTTP_THUMBNAILS_H_
#define GDA_SERVER_HTTP_THUMBNAILS_H_

#include <map>
#include <mutex>
#include <string>

#include "server/http/http_types.h"

namespace gda::http {

class Thumbnails {
 public:
  // `images_dir` holds oidx_N.jpg; URLs look like <prefix>oidx_6.jpg?w=256.
  Thumbnails(std::string prefix, std::string images_dir);
  // w is one of 128, 256 (default), 512; other values round up to the next one.
  HttpResponse Serve(const HttpRequest& req);
  size_t cached() const;

 private:
  std::string prefix_, dir_;
  mutable std::mutex mu_;
  std::map<std::string, HttpResponse> cache_;  // "oidx_6.jpg@256" -> response with body and ETag
};

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_THUMBNAILS_H_
