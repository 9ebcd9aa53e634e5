// PNG and PGM without OpenCV's codecs: our libpng encoder and decoder against OpenCV's
// (an independent implementation, linked by the tests only) and hand-written PGM bytes.
#include "sim/core/image_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sim/core/error.h"
#include "tests/support/input_error.h"

namespace millimap {
namespace {

using ::testing::HasSubstr;

cv::Mat Gradient(int channels) {
  cv::Mat image(5, 7, CV_8UC(channels));
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols * channels; ++c) {
      image.ptr<uint8_t>(r)[c] = static_cast<uint8_t>(r * 40 + c * 3);
    }
  }
  return image;
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

using testing::InputErrorOf;

TEST(ImageIo, PngRoundTripsAndOpenCvReadsItTheSame) {
  for (const int channels : {1, 3, 4}) {
    const cv::Mat image = Gradient(channels);
    const std::string bytes = EncodePng(image);
    EXPECT_TRUE(Same(DecodePng(bytes, "mem", /*keep_alpha=*/true), image)) << channels;
    const std::vector<uint8_t> raw(bytes.begin(), bytes.end());
    EXPECT_TRUE(Same(cv::imdecode(raw, cv::IMREAD_UNCHANGED), image)) << channels;
  }
}

TEST(ImageIo, ReadsOpenCvsPngsAndDropsAlphaUnlessAsked) {
  const cv::Mat bgra = Gradient(4);
  std::vector<uint8_t> raw;
  ASSERT_TRUE(cv::imencode(".png", bgra, raw));
  const std::string bytes(raw.begin(), raw.end());
  cv::Mat bgr;
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
  EXPECT_TRUE(Same(DecodePng(bytes, "mem"), bgr));
  EXPECT_TRUE(Same(DecodePng(bytes, "mem", true), bgra));
}

TEST(ImageIo, RefusesSixteenBitAndTruncatedPngs) {
  cv::Mat deep(3, 3, CV_16UC1, cv::Scalar(1000));
  std::vector<uint8_t> raw;
  ASSERT_TRUE(cv::imencode(".png", deep, raw));
  const std::string bytes(raw.begin(), raw.end());
  EXPECT_THAT(InputErrorOf([&] { DecodePng(bytes, "deep.png"); }),
              HasSubstr("expected an 8-bit image"));
  const std::string cut = EncodePng(Gradient(1)).substr(0, 40);
  EXPECT_THAT(InputErrorOf([&] { DecodePng(cut, "cut.png"); }),
              HasSubstr("cut.png: cannot decode PNG"));
  EXPECT_THAT(InputErrorOf([&] { DecodePng("GIF89a..", "x.gif"); }), HasSubstr("not a PNG file"));
}

TEST(ImageIo, PgmBinaryAndPlain) {
  const cv::Mat image = Gradient(1);
  EXPECT_TRUE(Same(DecodePgm(EncodePgm(image), "mem"), image));
  EXPECT_EQ(EncodePgm(image).substr(0, 11), "P5\n7 5\n255\n");
  // Plain PGM with a comment and maxval 15: 15 is white (255), 0 black, 5 is 5 * 17 = 85.
  const cv::Mat plain = DecodePgm("P2\n# made by hand\n3 1\n15\n0 5 15\n", "plain.pgm");
  ASSERT_EQ(plain.size(), cv::Size(3, 1));
  EXPECT_EQ(plain.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(plain.at<uint8_t>(0, 1), 85);
  EXPECT_EQ(plain.at<uint8_t>(0, 2), 255);
  EXPECT_THAT(InputErrorOf([] { DecodePgm("P5\n4 4\n255\nab", "short.pgm"); }),
              HasSubstr("short.pgm: file ends inside the image data"));
}

TEST(ImageIo, WriteImageByExtension) {
  const std::string dir = ::testing::TempDir() + "image_io_" + std::to_string(getpid());
  const cv::Mat image = Gradient(1);
  WriteImage(dir + "/a.png", image);
  WriteImage(dir + "/a.pgm", image);
  EXPECT_TRUE(Same(ReadImage(dir + "/a.png"), image));
  EXPECT_TRUE(Same(ReadImage(dir + "/a.pgm"), image));
  EXPECT_THAT(InputErrorOf([&] { WriteImage(dir + "/a.jpg", image); }),
              HasSubstr("written as .png or .pgm"));
  EXPECT_THAT(InputErrorOf([&] { ReadImage(dir + "/none.png"); }),
              HasSubstr("cannot open image file"));
}

}  // namespace
}  // namespace millimap
