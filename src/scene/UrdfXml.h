#pragma once
/// @file A URDF or SRDF file read with tinyxml2 (which knows every element's line, for messages):
/// what the file is (size, kind, xacro or not), and every number sensorplan uses from a URDF,
/// checked as written. Internal to src/scene (UrdfArm.cpp).
#include <tinyxml2.h>

#include <map>
#include <string>
#include <vector>

#include "YamlField.h"

namespace sensorplan::scene_detail {

/// A place in a URDF or SRDF file: "FILE:LINE: WHAT: ".
Where inFile(const std::string& file, int line, const std::string& what);

/// Attribute @p name of @p e, "" when absent.
std::string attribute(const tinyxml2::XMLElement* e, const char* name);

/// An XML file read with tinyxml2.
struct XmlFile {
    std::string path;
    std::string text;
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLElement* root = nullptr;
};

/// Reads @p path (a @p kind file, "URDF" or "SRDF", named by the scene field @p from) and checks
/// that it is a regular file of at most 16 MiB, well-formed XML, not a xacro file (a name ending in
/// .xacro or an <xacro:...> element: the message says how to expand it) and that its root is <robot>.
/// @throws InputError naming @p from or the file and line.
void readXml(const std::string& path, const std::string& kind, const Field& from, XmlFile& out);

/// Where each <link> and <joint> of a URDF sits, and the joints' <limit> elements.
struct UrdfLines {
    std::map<std::string, int> link, joint;
    std::map<std::string, std::vector<int>> collision;  ///< per link, one per <collision>
    std::map<std::string, const tinyxml2::XMLElement*> limit;
};

/// The lines of @p urdf's elements, after checking every number of every joint (origin; axis of a
/// joint that moves; limits) and of every link's <collision> as written: finite and in the scene
/// files' ranges (urdfdom reads "1e400" as inf and "nan" as NaN). Also refuses a link with two
/// parent joints and a revolute or prismatic joint without <limit>, naming the line.
/// @throws InputError naming the file, line, element, attribute and value.
UrdfLines scanUrdf(const XmlFile& urdf);

}  // namespace sensorplan::scene_detail
