#include "server/http/thumbnails.h"

#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

namespace gda::http {

Thumbnails::Thumbnails(std::string prefix, std::string images_dir) : prefix_(std::move(prefix)), dir_(std::move(images_dir)) {}

size_t Thumbnails::cached() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cache_.size();
}

HttpResponse Thumbnails::Serve(const HttpRequest& req) {
  static const std::regex kName("oidx_([0-9]{1,2})\\.jpg");
  std::string name = req.path.substr(prefix_.size());
  if (!std::regex_match(name, kName)) return HttpResponse::Text("not found\n", 404);
  int width = 256;
  if (auto w = req.query.find("w"); w != req.query.end()) {
    int asked = std::atoi(w->second.c_str());
    width = asked <= 128 ? 128 : asked <= 256 ? 256 : 512;
  }
  const std::string key = name + "@" + std::to_string(width);
  HttpResponse res;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = cache_.find(key);
    if (it != cache_.end()) res = it->second;
  }
  if (res.body.empty()) {
    // Decoding happens outside the lock; two threads racing on a cold entry
    // both encode the same bytes, which is harmless.
    cv::Mat image = cv::imread(dir_ + "/" + name, cv::IMREAD_COLOR);
    if (image.empty()) return HttpResponse::Text("not found\n", 404);
    if (image.cols > width) {
      double scale = static_cast<double>(width) / image.cols;
      cv::resize(image, image, cv::Size(), scale, scale, cv::INTER_AREA);
    }
    std::vector<uchar> jpeg;
    if (!cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 85}))
      return HttpResponse::Text("cannot encode thumbnail\n", 500);
    res.content_type = "image/jpeg";
    res.body.assign(jpeg.begin(), jpeg.end());
    char etag[32];
    std::snprintf(etag, sizeof etag, "\"t%zx\"", std::hash<std::string>{}(res.body));
    res.headers["ETag"] = etag;
    res.headers["Cache-Control"] = "public, max-age=86400";
    std::lock_guard<std::mutex> lock(mu_);
    cache_[key] = res;
  }
  auto inm = req.headers.find("if-none-match");
  if (inm != req.headers.end() && inm->second == res.headers["ETag"]) {
    HttpResponse not_modified{304, "", "", res.headers};
    return not_modified;
  }
  return res;
}

}  // namespace gda::http
