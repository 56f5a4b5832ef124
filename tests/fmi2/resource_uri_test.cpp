#include "resource_uri.hpp"

#include <gtest/gtest.h>

namespace gp::fmi2 {
namespace {

TEST(ResourceUri, AcceptsTheFileUriForms) {
  EXPECT_EQ(resourceDirectoryFromUri("file:///tmp/fmu/resources"), "/tmp/fmu/resources");
  EXPECT_EQ(resourceDirectoryFromUri("file:/tmp/fmu/resources"), "/tmp/fmu/resources");
  EXPECT_EQ(resourceDirectoryFromUri("file://localhost/tmp/fmu/resources"), "/tmp/fmu/resources");
  EXPECT_EQ(resourceDirectoryFromUri("FILE:///tmp/x"), "/tmp/x");
  EXPECT_EQ(resourceDirectoryFromUri("file://LocalHost/tmp/x"), "/tmp/x");
}

TEST(ResourceUri, DecodesPercentEncoding) {
  EXPECT_EQ(resourceDirectoryFromUri("file:///tmp/my%20fmu/res%2Fx"), "/tmp/my fmu/res/x");
  EXPECT_EQ(resourceDirectoryFromUri("file:///tmp/%C3%A9t%c3%a9"), "/tmp/\xC3\xA9t\xC3\xA9");
  // A '%' that is no escape is kept rather than failing.
  EXPECT_EQ(resourceDirectoryFromUri("file:///tmp/100%/x%2"), "/tmp/100%/x%2");
  EXPECT_EQ(resourceDirectoryFromUri("file:///tmp/a%00b"), std::nullopt);
}

TEST(ResourceUri, StripsTrailingSlashes) {
  EXPECT_EQ(resourceDirectoryFromUri("file:///tmp/fmu/resources/"), "/tmp/fmu/resources");
  EXPECT_EQ(resourceDirectoryFromUri("file:///"), "/");
}

TEST(ResourceUri, EmptyAndPlainPaths) {
  EXPECT_EQ(resourceDirectoryFromUri(""), "");
  EXPECT_EQ(resourceDirectoryFromUri("/tmp/plain"), "/tmp/plain");
}

TEST(ResourceUri, RefusesWhatIsNotLocal) {
  EXPECT_EQ(resourceDirectoryFromUri("http://example.com/x"), std::nullopt);
  EXPECT_EQ(resourceDirectoryFromUri("file://server/share/x"), std::nullopt);
  EXPECT_EQ(resourceDirectoryFromUri("file://localhostx/x"), std::nullopt);
  EXPECT_EQ(resourceDirectoryFromUri("file:relative/x"), std::nullopt);
  EXPECT_EQ(resourceDirectoryFromUri("relative/x"), std::nullopt);
  EXPECT_EQ(resourceDirectoryFromUri("file://"), std::nullopt);
}

}  // namespace
}  // namespace gp::fmi2
