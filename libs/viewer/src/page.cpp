// page_html(): the page template with three.js, the viewer's script and
// style, and the replay data inlined (one file, no network, no server).
#include <string_view>

#include "parts.hpp"

namespace ltlmp::viewer {

namespace assets {
extern const std::string_view three_js, orbit_controls_js, viewer_js, viewer_css, page_html;
}

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// Inside <script>, "</" could end the element early; in JSON "<\/" is the
// same string.
std::string escape_script_json(std::string json) {
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3))
    json.replace(at, 2, "<\\/");
  return json;
}

}  // namespace

namespace detail {

std::string fill_page(const std::string& title, const std::string& data) {
  std::string page(assets::page_html);
  // Filled in template order; inlined parts are not searched again, so their
  // text may contain anything.
  std::string out;
  std::size_t from = 0;
  const std::pair<std::string_view, std::string> parts[] = {
      {"@TITLE@", escape_html(title)},
      {"@STYLE@", std::string(assets::viewer_css)},
      {"@THREE@", std::string(assets::three_js)},
      {"@ORBIT@", std::string(assets::orbit_controls_js)},
      {"@DATA@", escape_script_json(data)},
      {"@VIEWER@", std::string(assets::viewer_js)},
  };
  for (const auto& [key, value] : parts) {
    const auto at = page.find(key, from);
    if (at == std::string::npos) throw std::logic_error("viewer: page template lacks " + std::string(key));
    out.append(page, from, at - from);
    out += value;
    from = at + key.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

}  // namespace detail

std::string page_html(const scene::Scenario& s, const planner::PlanFile& plan, const motion::World* world,
                      const PageOptions& opt) {
  const std::string data = replay_json(s, plan, world, opt);
  const std::string title = opt.title.empty() ? s.name() + ": " + plan.formula : opt.title;
  return detail::fill_page(title, data);
}

}  // namespace ltlmp::viewer
