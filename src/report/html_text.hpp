#pragma once

// Text for the report pages (mission_report.cpp, replay_report.cpp): escaping and numbers. Private to the report
// module.

#include <cstdio>
#include <string>

namespace vsnav::report::html_text {

/// `text` with &, <, > and " escaped, for HTML text and attribute values.
inline std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// `value` as printf's `format` writes it.
inline std::string number(double value, const char* format = "%.3f") {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

/// A row of a metrics table: the key, its value, what it means.
inline std::string row(const std::string& name, const std::string& value, const std::string& meaning) {
  return "<tr><th>" + name + "</th><td>" + value + "</td><td>" + meaning + "</td></tr>\n";
}

/// The page's head and style, and its title as heading.
inline std::string page_start(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + title +
         "</title>\n<style>\n"
         "body { font-family: sans-serif; margin: 2em auto; max-width: 1100px; color: #222; }\n"
         "table { border-collapse: collapse; margin: 1em 0; }\n"
         "th, td { border: 1px solid #ccc; padding: 0.3em 0.7em; text-align: left; }\n"
         "th { background: #f4f4f4; font-weight: normal; font-family: monospace; }\n"
         ".verdict { font-size: 1.4em; padding: 0.5em 0.8em; border-radius: 4px; }\n"
         ".success { background: #dff0d8; } .failure { background: #f2dede; } .neutral { background: #eef; }\n"
         "img, video { max-width: 100%; border: 1px solid #ddd; }\n"
         "</style>\n</head>\n<body>\n<h1>" +
         title + "</h1>\n";
}

}  // namespace vsnav::report::html_text
