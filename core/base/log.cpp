// The logging sink (see log.h).
#include "core/base/log.h"

#include <cstdio>
#include <mutex>

namespace specula {
namespace {

std::mutex gMutex;
constexpr LogLevel kMinimum = LogLevel::Info;

void defaultSink(LogLevel level, const std::string& message) {
  const char* prefix = "";
  switch (level) {
    case LogLevel::Debug: prefix = "debug: "; break;
    case LogLevel::Info: prefix = ""; break;
    case LogLevel::Warning: prefix = "warning: "; break;
    case LogLevel::Error: prefix = "error: "; break;
  }
  std::fprintf(stderr, "specula: %s%s\n", prefix, message.c_str());
}

LogSink gSink = defaultSink;

}  // namespace

LogSink setLogSink(LogSink sink) {
  std::lock_guard<std::mutex> lock(gMutex);
  LogSink previous = std::move(gSink);
  gSink = sink ? std::move(sink) : LogSink(defaultSink);
  return previous;
}

void logMessage(LogLevel level, const std::string& message) {
  std::lock_guard<std::mutex> lock(gMutex);
  if (level < kMinimum) return;
  gSink(level, message);
}

}  // namespace specula
