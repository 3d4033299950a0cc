#include "io/image_writer.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"

namespace thermal_slam {
namespace io {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

TEST(ImageWriterTest, PngRoundTrip) {
  cv::Mat image(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
  image.at<cv::Vec3b>(1, 2) = cv::Vec3b(0, 255, 0);
  const std::string path = TempPath("image_writer_test.png");
  ASSERT_TRUE(WritePng(path, image).ok());
  const cv::Mat read = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(read.rows, 4);
  EXPECT_EQ(read.at<cv::Vec3b>(1, 2), cv::Vec3b(0, 255, 0));
}

TEST(ImageWriterTest, RejectsBadImagesAndPaths) {
  EXPECT_FALSE(WritePng(TempPath("x.png"), cv::Mat()).ok());
  EXPECT_FALSE(WritePng(TempPath("x.png"), cv::Mat(2, 2, CV_32FC1)).ok());
  EXPECT_FALSE(WritePng("/nonexistent_dir/x.png", cv::Mat(2, 2, CV_8UC1)).ok());
}

TEST(ImageWriterTest, RosMapFiles) {
  cv::Mat occupancy(3, 5, CV_8UC1, cv::Scalar(205));
  occupancy.at<uchar>(0, 0) = 0;
  const std::string stem = TempPath("image_writer_map");
  ASSERT_TRUE(
      WriteRosMap(stem, occupancy, 0.05, Eigen::Vector2d(-1.5, 2.)).ok());
  std::ifstream pgm(stem + ".pgm", std::ios::binary);
  std::stringstream contents;
  contents << pgm.rdbuf();
  EXPECT_EQ(contents.str().substr(0, 11), "P5\n5 3\n255\n");
  EXPECT_EQ(contents.str().size(), 11u + 15u);
  EXPECT_EQ(contents.str()[11], '\0');
  std::ifstream yaml(stem + ".yaml");
  std::stringstream yaml_contents;
  yaml_contents << yaml.rdbuf();
  EXPECT_NE(yaml_contents.str().find("image: image_writer_map.pgm"),
            std::string::npos);
  EXPECT_NE(yaml_contents.str().find("origin: [-1.500000, 2.000000, 0.0]"),
            std::string::npos);
  EXPECT_EQ(yaml_contents.str().find('#'), std::string::npos);
}

TEST(ImageWriterTest, RosMapYamlStartsWithTheCommentLines) {
  const cv::Mat occupancy(2, 2, CV_8UC1, cv::Scalar(205));
  const std::string stem = TempPath("image_writer_commented_map");
  ASSERT_TRUE(WriteRosMap(stem, occupancy, 0.05, Eigen::Vector2d(1., 2.),
                          "frame: map\nsecond line")
                  .ok());
  std::ifstream yaml(stem + ".yaml");
  std::stringstream contents;
  contents << yaml.rdbuf();
  EXPECT_EQ(contents.str().rfind("# frame: map\n# second line\nimage: ", 0), 0u)
      << contents.str();
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
