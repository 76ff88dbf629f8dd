// The logging sink: every message of the library goes through here, so the CLI, the viewer and
// the tests can choose where it lands. Thread-safe. Depends on nothing but the standard library.
#pragma once

#include <functional>
#include <string>

namespace specula {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, const std::string&)>;

// Replaces the sink (default: stderr for Info and above, "specula: warning: ..." prefixes).
// Returns the previous one so callers (tests) can restore it.
LogSink setLogSink(LogSink sink);

void logMessage(LogLevel level, const std::string& message);
inline void logDebug(const std::string& m) { logMessage(LogLevel::Debug, m); }
inline void logInfo(const std::string& m) { logMessage(LogLevel::Info, m); }
inline void logWarning(const std::string& m) { logMessage(LogLevel::Warning, m); }
inline void logError(const std::string& m) { logMessage(LogLevel::Error, m); }

}  // namespace specula
