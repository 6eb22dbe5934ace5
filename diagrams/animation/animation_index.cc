#include "diagrams/animation/animation_index.h"

#include <fstream>
#include <stdexcept>

#include "diagrams/animation/markup_text.h"

namespace iac {
namespace {

constexpr char kStyle[] =
    "body{margin:0;padding:16px 24px;background:#1b1f27;color:#e6e9ee;"
    "font:14px/1.4 system-ui,sans-serif}"
    "h1{font-size:20px;font-weight:600}"
    "ul{display:flex;flex-wrap:wrap;gap:16px;padding:0;list-style:none}"
    "a{color:#e6e9ee;text-decoration:none}"
    "img{display:block;width:320px;border:1px solid #4a5263;border-radius:4px}"
    "li span{display:block;max-width:320px;padding-top:4px}";

}  // namespace

std::string AnimationIndex::Html(const std::string& heading, const std::vector<Entry>& entries) {
  const std::string title = MarkupText(heading);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + title +
      "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + title + "</h1>\n<ul>\n";
  for (const Entry& entry : entries) {
    const std::string name = MarkupText(entry.title);
    html += "<li><a href=\"" + MarkupText(entry.page_href) + "\"><img src=\"" +
            MarkupText(entry.still_href) + "\" alt=\"" + name + "\"><span>" + name +
            "</span></a></li>\n";
  }
  return html + "</ul>\n</body>\n</html>\n";
}

void AnimationIndex::Write(const std::string& heading, const std::vector<Entry>& entries,
                           const std::string& path) {
  const std::string html = Html(heading, entries);
  std::ofstream out(path, std::ios::binary);
  out << html;
  out.close();
  if (!out) throw std::runtime_error("AnimationIndex: cannot write '" + path + "'");
}

}  // namespace iac
