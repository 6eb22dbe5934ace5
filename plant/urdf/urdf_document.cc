#include "plant/urdf/urdf_document.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <utility>

#include <tinyxml.h>
#include <boost/locale/utf.hpp>

#include "plant/model/robot_model_error.h"

namespace iac {
namespace {

// The numeric attributes of URDF 1.0, by element: how many numbers each holds.
int NumberCount(const std::string& element, const std::string& attribute) {
  static const std::map<std::string, std::map<std::string, int>> kCounts{
      {"origin", {{"xyz", 3}, {"rpy", 3}}},
      {"axis", {{"xyz", 3}}},
      {"mass", {{"value", 1}}},
      {"inertia", {{"ixx", 1}, {"ixy", 1}, {"ixz", 1}, {"iyy", 1}, {"iyz", 1}, {"izz", 1}}},
      {"limit", {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}}},
      {"box", {{"size", 3}}},
      {"cylinder", {{"radius", 1}, {"length", 1}}},
      {"sphere", {{"radius", 1}}},
      {"mesh", {{"scale", 3}}},
      {"color", {{"rgba", 4}}},
      {"dynamics", {{"damping", 1}, {"friction", 1}}},
      {"safety_controller",
       {{"soft_lower_limit", 1}, {"soft_upper_limit", 1}, {"k_position", 1}, {"k_velocity", 1}}},
      {"calibration", {{"rising", 1}, {"falling", 1}}},
  };
  const auto e = kCounts.find(element);
  if (e == kCounts.end()) return 0;
  const auto a = e->second.find(attribute);
  return a == e->second.end() ? 0 : a->second;
}

// True if `text` is `count` finite numbers separated by white space (a leading '+' allowed).
bool AreFiniteNumbers(const char* text, int count) {
  const char* p = text;
  const char* const end = text + std::strlen(text);
  int found = 0;
  while (true) {
    while (p != end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (p == end) return found == count;
    if (*p == '+') ++p;
    double value = 0.0;
    const std::from_chars_result r = std::from_chars(p, end, value);
    if (r.ec != std::errc() || !std::isfinite(value)) return false;
    p = r.ptr;
    if (p != end && !std::isspace(static_cast<unsigned char>(*p))) return false;
    ++found;
  }
}

std::string Attribute(const TiXmlElement& element, const char* name) {
  const char* value = element.Attribute(name);
  return value ? value : "";
}

bool IsJointType(const std::string& type) {
  for (const char* known : {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"}) {
    if (type == known) return true;
  }
  return false;
}

}  // namespace

UrdfDocument::UrdfDocument(const std::string& xml, std::string source)
    : source_(std::move(source)) {
  CheckUtf8(xml);
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    Fail(Prefix(document.ErrorRow()), std::string("XML syntax error: ") + document.ErrorDesc());
  }
  const TiXmlElement* robot = document.RootElement();
  if (!robot || robot->ValueStr() != "robot") {
    Fail(Prefix(robot ? robot->Row() : 0),
         "the root element must be <robot>, got <" + (robot ? robot->ValueStr() : "") + ">");
  }
  if (Attribute(*robot, "name").empty()) {
    Fail(Prefix(robot->Row()), "robot: name is required, none found");
  }
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string& tag = e->ValueStr();
    if (tag == "link" || tag == "material") Add(tag, *e);
    if (tag == "link") link_order_.push_back(Attribute(*e, "name"));
    if (tag != "link" && tag != "material" && tag != "joint") ++ignored_[tag];
  }
  if (link_order_.empty()) Fail(Prefix(robot->Row()), "robot: a link is required, none found");
  std::vector<JointInfo> joints;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    Add("joint", *e);
    joints.push_back(ReadJoint(*e));
  }
  CheckParents(joints);
}

void UrdfDocument::Fail(const std::string& where, const std::string& problem) const {
  throw RobotModelError(where + problem);
}

std::string UrdfDocument::Prefix(int line) const {
  return source_ + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
}

void UrdfDocument::CheckUtf8(const std::string& xml) const {
  namespace utf = boost::locale::utf;
  int line = 1;
  auto line_start = xml.begin();
  for (auto p = xml.begin(); p != xml.end();) {
    const auto character = p;
    const utf::code_point c = utf::utf_traits<char>::decode(p, xml.end());
    if (c == '\n') {
      ++line;
      line_start = p;
    }
    if (c != 0 && c != utf::illegal && c != utf::incomplete) continue;
    const std::string at =
        " at byte " + std::to_string(character - line_start + 1) + " of the line";
    std::string got = "a NUL byte" + at;
    if (c != 0) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(*character));
      got = "byte " + std::string(byte) + at +
            (c == utf::incomplete ? ", which begins a character the text ends inside"
                                  : ", which begins no UTF-8 character");
    }
    Fail(Prefix(line), "the text must be UTF-8 without NUL bytes, got " + got);
  }
}

void UrdfDocument::Add(const std::string& kind, const TiXmlElement& element) {
  const std::string name = Attribute(element, "name");
  if (name.empty()) Fail(Prefix(element.Row()), kind + ": name is required, none found");
  auto [it, added] = entries_[kind].emplace(name, Entry{element.Row(), {}});
  if (!added && kind != "material") {  // urdfdom reports duplicate materials itself
    Fail(Prefix(element.Row()), kind + " '" + name + "': name must be unique, got a second '" +
                                    name + "' (the first at line " +
                                    std::to_string(it->second.line) + ")");
  }
  Index(kind, name, element, "", it->second);
}

void UrdfDocument::Index(const std::string& kind, const std::string& name,
                         const TiXmlElement& element, const std::string& path, Entry& entry) const {
  for (const TiXmlElement* e = element.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string inner = path.empty() ? e->ValueStr() : path + "/" + e->ValueStr();
    entry.lines.emplace(inner, e->Row());
    CheckNumbers(kind, name, *e, inner);
    Index(kind, name, *e, inner, entry);
  }
}

void UrdfDocument::CheckNumbers(const std::string& kind, const std::string& name,
                                const TiXmlElement& element, const std::string& path) const {
  for (const TiXmlAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
    const int count = NumberCount(element.ValueStr(), a->Name());
    if (count > 0 && !AreFiniteNumbers(a->Value(), count)) {
      Fail(Prefix(element.Row()) + kind + " '" + name + "': ",
           path + "/" + a->Name() + " must be " + std::to_string(count) + " finite number" +
               (count > 1 ? "s" : "") + ", got '" + a->Value() + "'");
    }
  }
}

std::string UrdfDocument::LinkOf(const TiXmlElement& joint, const char* tag) const {
  const std::string where = Where("joint", Attribute(joint, "name"), tag);
  const TiXmlElement* element = joint.FirstChildElement(tag);
  const std::string link = element ? Attribute(*element, "link") : "";
  if (link.empty()) Fail(where, std::string(tag) + "/link is required, none found");
  if (line("link", link) == 0) {
    Fail(where, std::string(tag) + "/link must name a link of this file, got '" + link + "'");
  }
  return link;
}

UrdfDocument::JointInfo UrdfDocument::ReadJoint(const TiXmlElement& element) const {
  JointInfo joint{Attribute(element, "name"), Attribute(element, "type"), "", ""};
  const std::string where = Where("joint", joint.name);
  if (!IsJointType(joint.type)) {
    Fail(where,
         "type must be revolute, continuous, prismatic or fixed (floating or planar only "
         "from link 'world' to the base), got '" +
             joint.type + "'");
  }
  joint.parent = LinkOf(element, "parent");
  joint.child = LinkOf(element, "child");
  if ((joint.type == "floating" || joint.type == "planar") && joint.parent != "world") {
    Fail(where, "type '" + joint.type +
                    "' is supported only from link 'world' to the base, got parent link '" +
                    joint.parent + "'");
  }
  const TiXmlElement* limit = element.FirstChildElement("limit");
  if (!limit && (joint.type == "revolute" || joint.type == "prismatic")) {
    Fail(where, "limit is required for a " + joint.type + " joint, none found (add <limit " +
                    "lower=\"...\" upper=\"...\" effort=\"...\" velocity=\"...\"/>" +
                    (joint.type == "revolute" ? ", or make it a continuous joint)" : ")"));
  }
  for (const char* field : {"effort", "velocity"}) {
    if (limit && !limit->Attribute(field)) {
      Fail(Where("joint", joint.name, "limit"),
           std::string("limit/") + field + " is required, none found");
    }
  }
  return joint;
}

void UrdfDocument::CheckParents(const std::vector<JointInfo>& joints) const {
  std::map<std::string, const JointInfo*> parent_joint;  // child link -> its joint
  for (const JointInfo& joint : joints) {
    const auto [it, added] = parent_joint.emplace(joint.child, &joint);
    if (!added) {
      Fail(Where("joint", joint.name),
           "child link '" + joint.child + "' already has parent joint '" + it->second->name +
               "' (line " + std::to_string(line("joint", it->second->name)) +
               "); a link has one parent only (URDF is a tree: no kinematic loops)");
    }
  }
  CheckLoops(parent_joint);
  CheckRoot(parent_joint, joints);
}

void UrdfDocument::CheckLoops(const std::map<std::string, const JointInfo*>& parent_joint) const {
  std::set<std::string> rooted;  // links known to lead up to a root
  for (const std::string& start : link_order_) {
    std::vector<std::string> path;
    std::string link = start;
    while (rooted.count(link) == 0 && parent_joint.count(link) > 0) {
      for (std::size_t i = 0; i < path.size(); ++i) {
        if (path[i] != link) continue;
        std::string loop = "'" + link + "'";  // parent to child, back to `link`
        for (std::size_t k = path.size(); k-- > i;) loop += " -> '" + path[k] + "'";
        Fail(Where("joint", parent_joint.at(link)->name),
             "closes the kinematic loop " + loop + "; URDF is a tree: loops are not supported");
      }
      path.push_back(link);
      link = parent_joint.at(link)->parent;
    }
    rooted.insert(path.begin(), path.end());
  }
}

void UrdfDocument::CheckRoot(const std::map<std::string, const JointInfo*>& parent_joint,
                             const std::vector<JointInfo>& joints) const {
  std::string root;
  for (const std::string& link : link_order_) {
    if (parent_joint.count(link) > 0) continue;
    if (!root.empty()) {
      Fail(Where("link", link), "has no parent joint, nor has link '" + root + "' (line " +
                                    std::to_string(line("link", root)) +
                                    "); a URDF must be one tree with one root");
    }
    root = link;
  }
  if (line("link", "world") == 0) return;
  if (root != "world") {
    Fail(Where("joint", parent_joint.at("world")->name),
         "child/link must not be 'world': 'world' is the inertial frame, the root");
  }
  std::vector<const JointInfo*> children;
  std::string names;
  for (const JointInfo& joint : joints) {
    if (joint.parent != "world") continue;
    children.push_back(&joint);
    names += (names.empty() ? "'" : ", '") + joint.name + "'";
  }
  if (children.size() != 1) {
    Fail(Where("link", "world"), "must have exactly one child joint (to the base), got " +
                                     std::to_string(children.size()) +
                                     (names.empty() ? "" : ": " + names));
  }
  const std::string& type = children[0]->type;
  if (type != "floating" && type != "planar" && type != "fixed") {
    Fail(
        Where("joint", children[0]->name),
        "type must be floating, planar or fixed from link 'world' to the base, got '" + type + "'");
  }
}

std::string UrdfDocument::Where(const std::string& kind, const std::string& name,
                                const std::string& path) const {
  const auto of_kind = entries_.find(kind);
  if (of_kind == entries_.end() || of_kind->second.count(name) == 0) return source_ + ": ";
  const Entry& entry = of_kind->second.at(name);
  int line = entry.line;
  for (std::string p = path; !p.empty();) {
    if (const auto it = entry.lines.find(p); it != entry.lines.end()) {
      line = it->second;
      break;
    }
    const std::size_t slash = p.find_last_of('/');
    p = slash == std::string::npos ? "" : p.substr(0, slash);
  }
  return Prefix(line) + kind + " '" + name + "': ";
}

std::string UrdfDocument::IgnoredElements() const {
  std::string text;
  for (const auto& [tag, count] : ignored_) {
    text += (text.empty() ? "" : ", ") + tag + " (" + std::to_string(count) + ")";
  }
  return text;
}

int UrdfDocument::line(const std::string& kind, const std::string& name) const {
  const auto of_kind = entries_.find(kind);
  if (of_kind == entries_.end()) return 0;
  const auto entry = of_kind->second.find(name);
  return entry == of_kind->second.end() ? 0 : entry->second.line;
}

std::string UrdfDocument::WhereMentioned(const std::string& message) const {
  for (const char* kind : {"joint", "link"}) {
    const auto of_kind = entries_.find(kind);
    if (of_kind == entries_.end()) continue;
    for (const auto& [name, entry] : of_kind->second) {
      if (message.find("[" + name + "]") != std::string::npos ||
          message.find("'" + name + "'") != std::string::npos) {
        return Where(kind, name);
      }
    }
  }
  return source_ + ": ";
}

}  // namespace iac
