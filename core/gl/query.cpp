// GPU timestamp queries (see query.h).
#include "core/gl/query.h"

#include <epoxy/gl.h>

#include "core/base/check.h"

namespace specula::gl {

void detail::deleteQuery(std::uint32_t name) { glDeleteQueries(1, &name); }

TimestampQuery TimestampQuery::create() {
  GLuint id = 0;
  glCreateQueries(GL_TIMESTAMP, 1, &id);
  TimestampQuery query;
  query.mName = detail::UniqueName<ObjectKind::Query, detail::deleteQuery>(id);
  return query;
}

void TimestampQuery::record() {
  SPECULA_CHECK(valid());
  glQueryCounter(mName.get(), GL_TIMESTAMP);
}

std::uint64_t TimestampQuery::nanoseconds() const {
  SPECULA_CHECK(valid());
  GLuint64 value = 0;
  glGetQueryObjectui64v(mName.get(), GL_QUERY_RESULT, &value);
  return static_cast<std::uint64_t>(value);
}

}  // namespace specula::gl
