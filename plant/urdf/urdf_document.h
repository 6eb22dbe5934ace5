#pragma once

#include <map>
#include <string>
#include <vector>

class TiXmlElement;

namespace iac {

/// The XML of one URDF text read with TinyXML (the parser urdfdom 3 itself uses), for what
/// urdfdom does not give: the line of every link, joint and material and of each element in
/// them, and the checks whose messages need those lines. Internal to plant/urdf/urdf_loader.cc.
class UrdfDocument {
 public:
  /// Parses `xml` (`source` names it in messages: a file name) and checks, throwing
  /// RobotModelError("source:line: joint 'name': <field> must be ..., got ..."):
  ///  - UTF-8 text without NUL bytes (at the line and byte of the first bad byte), before
  ///    TinyXML sees it: in UTF-8 it steps over a character's bytes at once, so a character
  ///    cut short at the end would make it read past the text;
  ///  - XML syntax (at the parser's line) and a root element <robot name="...">;
  ///  - links and joints named, each name once; materials named;
  ///  - every numeric attribute (origin xyz, inertia ixx, limit effort, box size, ...) the
  ///    right count of finite numbers;
  ///  - joints: type revolute, continuous, prismatic or fixed (floating and planar only
  ///    from link 'world' to the base), a limit with effort and velocity where URDF requires
  ///    one, parent and child links that exist (a mimic joint is the loader's to judge);
  ///  - the tree: one parent joint per link (no kinematic loops), one root; a 'world' link
  ///    is that root with exactly one child joint, floating, planar or fixed.
  UrdfDocument(const std::string& xml, std::string source);

  /// "source:line: link 'name': ", the line of the element at `path` (e.g. "inertial/mass")
  /// inside the link or joint `name` (`kind` "link" or "joint"), or of its nearest enclosing
  /// element found: the link or joint itself when `path` is empty.
  std::string Where(const std::string& kind, const std::string& name,
                    const std::string& path = "") const;
  /// The elements of <robot> that IAC does not read (gazebo, transmission, frame, a
  /// namespaced extension such as drake:...), each with how often it appears, e.g.
  /// "gazebo (3), transmission (2)"; empty if there are none.
  std::string IgnoredElements() const;
  /// The line of link or joint `name` (`kind` "link" or "joint"); 0 if there is none.
  int line(const std::string& kind, const std::string& name) const;
  /// Where() for the first link or joint named in `message` as [name] or 'name' (urdfdom's
  /// messages do that), else "source: ".
  std::string WhereMentioned(const std::string& message) const;

 private:
  // Where an element is: its line and the first line of each element inside it, by path.
  struct Entry {
    int line = 0;
    std::map<std::string, int> lines;
  };
  struct JointInfo {
    std::string name, type, parent, child;
  };

  [[noreturn]] void Fail(const std::string& where, const std::string& problem) const;
  std::string Prefix(int line) const;
  void CheckUtf8(const std::string& xml) const;
  void Add(const std::string& kind, const TiXmlElement& element);
  void Index(const std::string& kind, const std::string& name, const TiXmlElement& element,
             const std::string& path, Entry& entry) const;
  void CheckNumbers(const std::string& kind, const std::string& name, const TiXmlElement& element,
                    const std::string& path) const;
  JointInfo ReadJoint(const TiXmlElement& element) const;
  std::string LinkOf(const TiXmlElement& joint, const char* tag) const;
  void CheckParents(const std::vector<JointInfo>& joints) const;
  void CheckLoops(const std::map<std::string, const JointInfo*>& parent_joint) const;
  void CheckRoot(const std::map<std::string, const JointInfo*>& parent_joint,
                 const std::vector<JointInfo>& joints) const;

  std::string source_;
  std::vector<std::string> link_order_;  // document order
  std::map<std::string, int> ignored_;   // elements of <robot> not read, by tag
  std::map<std::string, std::map<std::string, Entry>> entries_;  // kind -> name -> Entry
};

}  // namespace iac
