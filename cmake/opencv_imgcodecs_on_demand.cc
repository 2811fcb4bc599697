// cv::imread and cv::imencode, the two imgcodecs calls gda makes (thumbnails in
// server/http), forwarded to libopencv_imgcodecs loaded on the first call.
// Why: Debian's imgcodecs links GDAL, GDCM, OpenEXR, Poppler and ~120 other
// libraries; linking it made every gda process (each retrain shard, every
// `gda --help`) spend ~0.1 s in the dynamic loader and those libraries'
// initialisers. Thread-safe (the library is opened once, under a static).
// If it cannot be opened, imread returns an empty Mat and imencode false, and
// the reason goes to stderr once.
#include <dlfcn.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#ifndef GDA_IMGCODECS_SONAME
#error "GDA_IMGCODECS_SONAME must name the imgcodecs library to open (cmake/FindOpenCVParts.cmake sets it)"
#endif

namespace cv {
namespace {

using ImreadFn = Mat (*)(const String&, int);
using ImencodeFn = bool (*)(const String&, InputArray, std::vector<uchar>&, const std::vector<int>&);

struct Imgcodecs {
  ImreadFn imread = nullptr;
  ImencodeFn imencode = nullptr;
};

const Imgcodecs& Library() {
  static const Imgcodecs lib = [] {
    Imgcodecs l;
    void* handle = dlopen(GDA_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      std::fprintf(stderr, "gda: cannot load %s: %s\n", GDA_IMGCODECS_SONAME, dlerror());
      return l;
    }
    // The libstdc++ (C++11 ABI) mangled names of the declarations in opencv2/imgcodecs.hpp.
    l.imread = reinterpret_cast<ImreadFn>(dlsym(handle, "_ZN2cv6imreadERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEEi"));
    l.imencode = reinterpret_cast<ImencodeFn>(dlsym(
        handle, "_ZN2cv8imencodeERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS_11_InputArrayERSt6vectorIhSaIhEERKSB_IiSaIiEE"));
    if (!l.imread || !l.imencode) std::fprintf(stderr, "gda: %s lacks imread or imencode\n", GDA_IMGCODECS_SONAME);
    return l;
  }();
  return lib;
}

}  // namespace

Mat imread(const String& filename, int flags) {
  const Imgcodecs& lib = Library();
  return lib.imread ? lib.imread(filename, flags) : Mat();
}

bool imencode(const String& ext, InputArray img, std::vector<uchar>& buf, const std::vector<int>& params) {
  const Imgcodecs& lib = Library();
  return lib.imencode && lib.imencode(ext, img, buf, params);
}

}  // namespace cv
