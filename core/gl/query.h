// TimestampQuery: a GPU timestamp (glQueryCounter(GL_TIMESTAMP)) for timing nested passes, such
// as the nodes of a reflection tree, where GL_TIME_ELAPSED queries cannot nest. Free of GL headers.
#pragma once

#include <cstdint>

#include "core/gl/types.h"

namespace specula::gl {

class TimestampQuery {
 public:
  TimestampQuery() = default;
  // A query object of target GL_TIMESTAMP (never reused for another target: some drivers
  // refuse that). Precondition: a current context.
  static TimestampQuery create();

  // Records the GPU time at which every command issued so far has completed.
  void record();
  // Nanoseconds of the last record(), waiting for the GPU if needed. Precondition: record()
  // was called since create().
  std::uint64_t nanoseconds() const;

  bool valid() const { return mName.get() != 0; }

 private:
  detail::UniqueName<ObjectKind::Query, detail::deleteQuery> mName;
};

}  // namespace specula::gl
