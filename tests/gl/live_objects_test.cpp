// The live GL object counters (core/gl/live_objects.h) without GL: UniqueName with a stand-in
// deleter counts creation, destruction and bytes, and moves hand the count over.
#include "core/gl/live_objects.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "core/gl/types.h"

namespace specula {
namespace {

std::vector<std::uint32_t> gDeleted;
void fakeDelete(std::uint32_t name) { gDeleted.push_back(name); }
using FakeBuffer = gl::detail::UniqueName<gl::ObjectKind::Buffer, fakeDelete>;
using FakeTexture = gl::detail::UniqueName<gl::ObjectKind::Texture, fakeDelete>;

// Counts and bytes of `kind` relative to `start`.
std::int64_t countSince(const gl::LiveObjects& start, gl::ObjectKind kind) {
  return (gl::liveObjects() - start).countOf(kind);
}
std::int64_t bytesSince(const gl::LiveObjects& start, gl::ObjectKind kind) {
  return (gl::liveObjects() - start).bytesOf(kind);
}

TEST(LiveObjects, CreationAndDestructionCountPerKindWithBytes) {
  gDeleted.clear();
  const gl::LiveObjects start = gl::liveObjects();
  {
    FakeBuffer a(7, 1000);
    FakeTexture t(8, 4096);
    EXPECT_EQ(countSince(start, gl::ObjectKind::Buffer), 1);
    EXPECT_EQ(bytesSince(start, gl::ObjectKind::Buffer), 1000);
    EXPECT_EQ(countSince(start, gl::ObjectKind::Texture), 1);
    EXPECT_EQ(bytesSince(start, gl::ObjectKind::Texture), 4096);
    EXPECT_EQ(countSince(start, gl::ObjectKind::Framebuffer), 0);
    EXPECT_EQ((gl::liveObjects() - start).totalCount(), 2);
    EXPECT_EQ((gl::liveObjects() - start).textureBytes(), 4096);
  }
  EXPECT_EQ(gl::liveObjects(), start);
  EXPECT_EQ(gDeleted, (std::vector<std::uint32_t>{8, 7}));
}

TEST(LiveObjects, MovesHandTheCountOverAndNameZeroIsNotCounted) {
  gDeleted.clear();
  const gl::LiveObjects start = gl::liveObjects();
  FakeBuffer empty(0, 123);  // no object: nothing counted, nothing deleted
  EXPECT_EQ(gl::liveObjects(), start);
  EXPECT_EQ(empty.bytes(), 0);
  FakeBuffer a(1, 64);
  FakeBuffer b(std::move(a));
  EXPECT_EQ(a.get(), 0u);
  EXPECT_EQ(a.bytes(), 0);
  EXPECT_EQ(b.bytes(), 64);
  EXPECT_EQ(countSince(start, gl::ObjectKind::Buffer), 1);
  EXPECT_EQ(bytesSince(start, gl::ObjectKind::Buffer), 64);

  // Move assignment over a live object deletes and uncounts the old one.
  FakeBuffer c(2, 16);
  EXPECT_EQ(countSince(start, gl::ObjectKind::Buffer), 2);
  c = std::move(b);
  EXPECT_EQ(gDeleted, (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(countSince(start, gl::ObjectKind::Buffer), 1);
  EXPECT_EQ(bytesSince(start, gl::ObjectKind::Buffer), 64);
  // Self-move leaves it alone.
  FakeBuffer& alias = c;
  c = std::move(alias);
  EXPECT_EQ(c.get(), 1u);
  EXPECT_EQ(countSince(start, gl::ObjectKind::Buffer), 1);

  c.reset();
  c.reset();  // twice: deletes once
  EXPECT_EQ(gDeleted, (std::vector<std::uint32_t>{2, 1}));
  EXPECT_EQ(gl::liveObjects(), start);
}

TEST(LiveObjects, FormatsNonZeroKinds) {
  gl::LiveObjects objects;
  EXPECT_EQ(gl::formatLiveObjects(objects), "none");
  objects.count[static_cast<std::size_t>(gl::ObjectKind::Texture)] = 3;
  objects.bytes[static_cast<std::size_t>(gl::ObjectKind::Texture)] = 3 << 20;
  objects.count[static_cast<std::size_t>(gl::ObjectKind::Framebuffer)] = 2;
  EXPECT_EQ(gl::formatLiveObjects(objects), "texture 3 (3.0 MiB), framebuffer 2");
  gl::LiveObjects fewer;
  fewer.count[static_cast<std::size_t>(gl::ObjectKind::Framebuffer)] = 3;
  EXPECT_EQ(gl::formatLiveObjects(fewer - objects), "texture -3 (-3.0 MiB), framebuffer 1");
  for (std::size_t i = 0; i < gl::kObjectKinds; ++i)
    EXPECT_STRNE(gl::toString(static_cast<gl::ObjectKind>(i)), "?");
}

}  // namespace
}  // namespace specula
