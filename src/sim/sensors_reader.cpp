// The reader of <sensors> (sensors_reader.hpp), for world files and rover URDFs alike: each sensor at most
// once but <lidar> and <camera>, none with children; the single sensors' numbers from the schema's rows.

#include "sensors_reader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <string>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/world.hpp"
#include "text.hpp"
#include "world_element.hpp"

namespace mobmanip::sim::detail {
namespace {

// The name, link, mount and rate of a sensor element (<lidar>, <camera>): `count` of its kind so far,
// `names` theirs; the name names a file or folder (`names_what`), so it holds only [A-Za-z0-9_-].
template <class Spec>
void read_mount(const Element& e, const std::string& file, const std::string& kind, std::map<std::string, int>& names,
                std::size_t count, const char* names_what, Spec& spec) {
  spec.name = e.text("name", kind + "_" + std::to_string(count + 1));
  spec.named = e.has("name");
  unique_name(file, e.line(), kind, spec.name, names);
  const auto file_char = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'; };
  if (!std::all_of(spec.name.begin(), spec.name.end(), file_char))
    e.fail("attribute 'name' of <" + kind + ">: " + quote(spec.name) +
           " may hold only letters, digits, '_' and '-' (it names " + names_what + ")");
  spec.link = e.text("link", spec.link);
  if (e.has("link") && spec.link.empty()) e.fail("attribute 'link' of <" + kind + "> is empty");
  e.vec3("xyz", spec.xyz, 100.0);
  e.angles3("rpy_deg", spec.rpy);
  e.number("rate_hz", spec.rate_hz, 0.1, 1.0 / kMinDt);
}

// a <lidar> of <sensors>: mount, rays, ranges, noise (the cross checks are check_sensors()'s)
void read_lidar(const tinyxml2::XMLElement* t, const std::string& file, SensorsSpec& s,
                std::map<std::string, int>& names) {
  Element e(t, file,
            {"name", "link", "xyz", "rpy_deg", "rate_hz", "beams", "channels", "azimuth_min_deg", "azimuth_max_deg",
             "elevation_min_deg", "elevation_max_deg", "range_min", "range_max", "noise"});
  LidarSpec l;
  l.line = e.line();
  read_mount(e, file, "lidar", names, s.lidars.size(), "the scan file NAME.scan", l);
  double beams = l.beams, channels = l.channels;
  e.scalar("beams", beams, 1.0, 65536.0, true);
  e.scalar("channels", channels, 1.0, 1024.0, true);
  l.beams = static_cast<int>(beams);
  l.channels = static_cast<int>(channels);
  e.angle("azimuth_min_deg", l.azimuth_min, -360.0, 360.0);
  e.angle("azimuth_max_deg", l.azimuth_max, -360.0, 360.0);
  e.angle("elevation_min_deg", l.elevation_min, -90.0, 90.0);
  e.angle("elevation_max_deg", l.elevation_max, -90.0, 90.0);
  e.number("range_min", l.range_min, 0.0, 1e4);
  e.number("range_max", l.range_max, 1e-3, 1e4);
  e.number("noise", l.noise, 0.0, 10.0);
  s.lidars.push_back(l);
}

// a <camera> of <sensors>: mount, image size, intrinsics, depth (the cross checks are check_sensors()'s)
void read_camera(const tinyxml2::XMLElement* t, const std::string& file, SensorsSpec& s,
                 std::map<std::string, int>& names) {
  Element e(t, file,
            {"name", "link", "xyz", "rpy_deg", "rate_hz", "width", "height", "fov_deg", "near", "far", "depth",
             "depth_noise"});
  CameraSensorSpec c;
  c.line = e.line();
  read_mount(e, file, "camera", names, s.cameras.size(), "the image folder DIR/NAME/", c);
  double width = c.width, height = c.height;
  e.scalar("width", width, 1.0, kMaxCameraSide, true);
  e.scalar("height", height, 1.0, kMaxCameraSide, true);
  c.width = static_cast<int>(width);
  c.height = static_cast<int>(height);
  e.angle("fov_deg", c.fov_y, -360.0, 360.0);  // (0, 180): check_sensors(), with near < far
  e.number("near", c.near_clip, 1e-3, 1e4);
  e.number("far", c.far_clip, 1e-3, 1e4);
  e.boolean("depth", c.depth);
  e.number("depth_noise", c.depth_noise, 0.0, 10.0);
  s.cameras.push_back(c);
}

}  // namespace

// <sensors> of `file` into w.sensors (the schema's rows, which read the sensors' numbers, address a world)
void read_sensors_into(const tinyxml2::XMLElement* c, const std::string& file, WorldDescription& w) {
  Element(c, file, {});
  std::map<std::string, int> lidar_names, camera_names;
  SensorsSpec& s = w.sensors;
  for (const tinyxml2::XMLElement* t = c->FirstChildElement(); t; t = t->NextSiblingElement()) {
    check_no_children(t, file);
    const std::string kind = t->Name();
    if (kind == "lidar") {
      read_lidar(t, file, s, lidar_names);
      continue;
    }
    if (kind == "camera") {
      read_camera(t, file, s, camera_names);
      continue;
    }
    bool* enabled = nullptr;  // the kind's
    int* line = nullptr;
    for_each_single_sensor([&](const char* element, auto member) {
      if (kind != element) return;
      enabled = &(s.*member).enabled;
      line = &(s.*member).line;
    });
    const std::string where = file + ":" + std::to_string(t->GetLineNum()) + ": ";
    if (!enabled) {
      std::string allowed;
      for_each_single_sensor([&](const char* element, auto) { allowed += std::string(element) + ", "; });
      throw InputError(where + "unknown element <" + kind + "> in <sensors> (allowed: " + allowed + "lidar, camera)");
    }
    if (*enabled)
      throw InputError(where + "<" + kind + "> may appear only once (first on line " + std::to_string(*line) + ")");
    const char* text_attribute = kind == "imu" ? "link" : kind == "force_torque" ? "joint" : nullptr;
    Element e(t, file, text_attribute ? attributes(kind, {text_attribute}) : attributes(kind, {}));
    *enabled = true;
    *line = e.line();
    if (text_attribute) {
      std::string& value = kind == "imu" ? s.imu.link : s.force_torque.joint;
      value = e.text(text_attribute, value);
      if (e.has(text_attribute) && value.empty())
        e.fail("attribute '" + std::string(text_attribute) + "' of <" + kind + "> is empty");
    }
    read_schema_attributes(e, kind, w);
  }
}

SensorsSpec read_sensors_element(const tinyxml2::XMLElement* sensors, const std::string& file) {
  WorldDescription holder;
  read_sensors_into(sensors, file, holder);
  return std::move(holder.sensors);
}

}  // namespace mobmanip::sim::detail
