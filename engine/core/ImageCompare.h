#pragma once
#include <string>

#include "Image.h"

namespace td {

// How two images may differ and still count as equal. Both limits are needed: a channel limit
// alone fails on one moved edge pixel; a pixel-fraction limit alone accepts a wrong tint.
struct ImageTolerance {
  int maxChannelDifference = 0;      // a pixel differs when any channel differs by more
  double maxDifferingFraction = 0;   // fraction of pixels allowed to differ
};

struct ImageComparison {
  bool sameSize = false;
  int maxChannelDifference = 0;   // over all pixels
  long differingPixels = 0;       // over the tolerance's channel limit
  double differingFraction = 0;
  bool passes(const ImageTolerance& t) const {
    return sameSize && differingFraction <= t.maxDifferingFraction;
  }
  std::string describe() const;
};

ImageComparison compareImages(const Image& a, const Image& b, const ImageTolerance& t);

// Peak signal-to-noise ratio of two 8-bit pictures over their colour channels (alpha left out),
// in dB: infinite when they are equal, 0 when their sizes differ.
double peakSignalToNoise(const Image& a, const Image& b);

// A visual diff: differing pixels red, the rest a dimmed copy of `a`.
Image diffImage(const Image& a, const Image& b, const ImageTolerance& t);

}  // namespace td
