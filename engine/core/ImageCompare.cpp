#include "ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace td {

static int channelDifference(const uint8_t* p, const uint8_t* q) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
  return d;
}

ImageComparison compareImages(const Image& a, const Image& b, const ImageTolerance& t) {
  ImageComparison r;
  r.sameSize = a.width == b.width && a.height == b.height;
  if (!r.sameSize) return r;
  const long n = static_cast<long>(a.width) * a.height;
  for (long i = 0; i < n; ++i) {
    const int d = channelDifference(&a.pixels[i * 4], &b.pixels[i * 4]);
    r.maxChannelDifference = std::max(r.maxChannelDifference, d);
    if (d > t.maxChannelDifference) ++r.differingPixels;
  }
  r.differingFraction = n ? double(r.differingPixels) / double(n) : 0.0;
  return r;
}

double peakSignalToNoise(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size() || a.pixels.empty())
    return 0.0;
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d * d;
    ++n;
  }
  return sum == 0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / (sum / double(n)));
}

std::string ImageComparison::describe() const {
  if (!sameSize) return "sizes differ";
  std::ostringstream o;
  o << "max channel difference " << maxChannelDifference << ", " << differingPixels
    << " pixels over the limit (" << differingFraction * 100.0 << "%)";
  return o.str();
}

Image diffImage(const Image& a, const Image& b, const ImageTolerance& t) {
  Image out = a;
  if (a.width != b.width || a.height != b.height) return out;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    const bool differs = channelDifference(&a.pixels[i], &b.pixels[i]) > t.maxChannelDifference;
    for (int c = 0; c < 3; ++c)
      out.pixels[i + c] = differs ? (c == 0 ? 255 : 0) : static_cast<uint8_t>(a.pixels[i + c] / 4);
    out.pixels[i + 3] = 255;
  }
  return out;
}

}  // namespace td
