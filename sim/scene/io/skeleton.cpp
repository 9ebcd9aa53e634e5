#include "sim/scene/io/skeleton.h"

#include <array>

namespace millimap {
namespace {

// The 8 neighbours, clockwise from north, in (dx, dy) with y down (image rows).
const std::array<cv::Point, 8> kNeighbours = {{{0, -1}, {1, -1}, {1, 0}, {1, 1},
                                                   {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}}};

}  // namespace

cv::Mat ThinZhangSuen(const cv::Mat& mask) {
  // Work on a copy with a one-pixel empty border, so every pixel has 8 neighbours.
  cv::Mat img = cv::Mat::zeros(mask.rows + 2, mask.cols + 2, CV_8U);
  img(cv::Rect(1, 1, mask.cols, mask.rows)).setTo(1, mask != 0);
  std::vector<cv::Point> remove;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (int y = 1; y < img.rows - 1; ++y) {
        for (int x = 1; x < img.cols - 1; ++x) {
          if (!img.at<uint8_t>(y, x)) continue;
          // P2..P9 clockwise from north.
          std::array<int, 8> p;
          for (int k = 0; k < 8; ++k)
            p[k] = img.at<uint8_t>(y + kNeighbours[k].y, x + kNeighbours[k].x);
          int b = 0, a = 0;
          for (int k = 0; k < 8; ++k) {
            b += p[k];
            a += p[k] == 0 && p[(k + 1) % 8] == 1;  // 0 -> 1 transitions around the pixel
          }
          if (b < 2 || b > 6 || a != 1) continue;
          // Pass 1: P2 P4 P6 = 0 and P4 P6 P8 = 0; pass 2: P2 P4 P8 = 0 and P2 P6 P8 = 0.
          const bool ok = pass == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                    : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
          if (ok) remove.push_back({x, y});
        }
      }
      for (const cv::Point& q : remove) img.at<uint8_t>(q) = 0;
      changed = changed || !remove.empty();
    }
  }
  return img(cv::Rect(1, 1, mask.cols, mask.rows)).clone();
}

std::vector<PixelChain> TraceSkeleton(const cv::Mat& skeleton) {
  const int w = skeleton.cols, h = skeleton.rows;
  auto set = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && skeleton.at<uint8_t>(y, x) != 0;
  };
  // Adjacency bit k of pixel (x, y): neighbour k is set and m-adjacent.
  cv::Mat adjacency = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!set(x, y)) continue;
      uint8_t bits = 0;
      for (int k = 0; k < 8; ++k) {
        const cv::Point d = kNeighbours[k];
        if (!set(x + d.x, y + d.y)) continue;
        // A diagonal counts only when neither shared 4-neighbour is set.
        if (k % 2 == 1 && (set(x + d.x, y) || set(x, y + d.y))) continue;
        bits |= static_cast<uint8_t>(1 << k);
      }
      adjacency.at<uint8_t>(y, x) = bits;
    }
  }
  auto degree = [&](const cv::Point& p) { return __builtin_popcount(adjacency.at<uint8_t>(p)); };
  cv::Mat used = cv::Mat::zeros(h, w, CV_8U);  // adjacency bits already in a chain
  auto use = [&](const cv::Point& p, int k) {
    used.at<uint8_t>(p) |= static_cast<uint8_t>(1 << k);
    const cv::Point q = p + kNeighbours[k];
    used.at<uint8_t>(q) |= static_cast<uint8_t>(1 << ((k + 4) % 8));
  };
  auto free_edge = [&](const cv::Point& p) {
    const int bits = adjacency.at<uint8_t>(p) & ~used.at<uint8_t>(p);
    for (int k = 0; k < 8; ++k) {
      if (bits & (1 << k)) return k;
    }
    return -1;
  };
  // Walks from p along edge k until a pixel of degree != 2 or one with no unused edge left.
  auto walk = [&](cv::Point p, int k, PixelChain* chain) {
    chain->pixels.push_back(p);
    while (k >= 0) {
      use(p, k);
      p += kNeighbours[k];
      chain->pixels.push_back(p);
      if (degree(p) != 2) break;
      k = free_edge(p);
    }
  };
  std::vector<PixelChain> chains;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const cv::Point p(x, y);
      if (!set(x, y) || degree(p) == 2) continue;
      if (degree(p) == 0) {
        chains.push_back({{p}, false});
        continue;
      }
      for (int k; (k = free_edge(p)) >= 0;) {
        PixelChain chain;
        walk(p, k, &chain);
        chains.push_back(std::move(chain));
      }
    }
  }
  // What is left are rings of degree-2 pixels.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const cv::Point p(x, y);
      if (!set(x, y)) continue;
      const int k = free_edge(p);
      if (k < 0) continue;
      PixelChain chain;
      walk(p, k, &chain);
      // The walk ends back at p: drop the repeated first pixel.
      if (chain.pixels.size() > 1 && chain.pixels.back() == chain.pixels.front())
        chain.pixels.pop_back();
      chain.closed = true;
      chains.push_back(std::move(chain));
    }
  }
  return chains;
}

}  // namespace millimap
