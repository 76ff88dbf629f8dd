// Names of the reflection methods (see render_settings.h).
#include "core/render/frame/render_settings.h"

#include <initializer_list>

namespace specula {

const char* toString(ReflectionMethod method) {
  switch (method) {
    case ReflectionMethod::ReflectionTracing: return "reflection-tracing";
    case ReflectionMethod::Stencil: return "stencil";
    case ReflectionMethod::Traditional: return "traditional";
  }
  return "unknown";
}

std::optional<ReflectionMethod> parseReflectionMethod(std::string_view text) {
  for (ReflectionMethod m : {ReflectionMethod::ReflectionTracing, ReflectionMethod::Stencil,
                             ReflectionMethod::Traditional}) {
    if (text == toString(m)) return m;
  }
  return std::nullopt;
}

namespace {

// The enum value whose toString() is `text`, among `values`.
template <typename E>
std::optional<E> parseAmong(std::string_view text, std::initializer_list<E> values) {
  for (E value : values) {
    if (text == toString(value)) return value;
  }
  return std::nullopt;
}

}  // namespace

const char* toString(CurvedMethod method) {
  switch (method) {
    case CurvedMethod::None: return "none";
    case CurvedMethod::ViewDependent: return "view-dependent";
    case CurvedMethod::ViewIndependent: return "view-independent";
    case CurvedMethod::Traced: return "traced";
    case CurvedMethod::Auto: return "auto";
  }
  return "unknown";
}

std::optional<CurvedMethod> parseCurvedMethod(std::string_view text) {
  if (text == "cube") return CurvedMethod::ViewIndependent;
  return parseAmong(text, {CurvedMethod::None, CurvedMethod::ViewDependent,
                           CurvedMethod::ViewIndependent, CurvedMethod::Traced,
                           CurvedMethod::Auto});
}

const char* toString(SphereProjection projection) {
  switch (projection) {
    case SphereProjection::Ball: return "ball";
    case SphereProjection::Perspective: return "perspective";
  }
  return "unknown";
}

const char* toString(EnvMap map) {
  switch (map) {
    case EnvMap::Cube: return "cube";
    case EnvMap::Paraboloid: return "paraboloid";
  }
  return "unknown";
}

const char* toString(EnvCorrection correction) {
  switch (correction) {
    case EnvCorrection::Off: return "off";
    case EnvCorrection::Distance: return "distance";
    case EnvCorrection::Box: return "box";
    case EnvCorrection::Auto: return "auto";
  }
  return "unknown";
}

const char* toString(EnvUpdate update) {
  switch (update) {
    case EnvUpdate::OnChange: return "on-change";
    case EnvUpdate::EveryFrame: return "every-frame";
    case EnvUpdate::TimeSliced: return "time-sliced";
  }
  return "unknown";
}

const char* toString(GlossFilter filter) {
  switch (filter) {
    case GlossFilter::Gaussian: return "gaussian";
    case GlossFilter::Uniform: return "uniform";
  }
  return "unknown";
}

}  // namespace specula
