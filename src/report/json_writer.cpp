// A minimal indented JSON writer.
#include "json_writer.hpp"

#include <array>
#include <cstdio>

#include "format.hpp"
#include "snarc/io/utf8.hpp"

namespace snarc::report::detail {

// Escape what JSON requires (RFC 8259 section 7).
std::string json_quote(std::string_view s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    // Bytes that are not UTF-8 (a model's names are raw bytes) as U+FFFD: the document stays JSON.
    if (const std::size_t n = io::utf8_length(s, i); n == 0) {
      out += "\\ufffd";
      continue;
    } else if (n > 1) {
      out.append(s.substr(i, n));
      i += n - 1;
      continue;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          std::array<char, 8> buf{};
          std::snprintf(buf.data(), buf.size(), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf.data();
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
  return out;
}

// Line break and indentation for the current depth.
void JsonWriter::newline() {
  out_.push_back('\n');
  out_.append(2 * first_.size(), ' ');
}

// Separator before a value: a comma unless first; none right after a key.
void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_.push_back(',');
    first_.back() = false;
    newline();
  }
}

// Containers.
void JsonWriter::begin_object() {
  before_value();
  out_.push_back('{');
  first_.push_back(true);
}
void JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_.push_back('}');
}
void JsonWriter::begin_array() {
  before_value();
  out_.push_back('[');
  first_.push_back(true);
}
void JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_.push_back(']');
}

// Member name.
void JsonWriter::key(std::string_view k) {
  before_value();
  out_ += json_quote(k);
  out_ += ": ";
  after_key_ = true;
}

// Scalars.
void JsonWriter::value(std::string_view s) {
  before_value();
  out_ += json_quote(s);
}
void JsonWriter::value(double v) {
  before_value();
  out_ += json_number(v);
}
void JsonWriter::value(bool b) {
  before_value();
  out_ += b ? "true" : "false";
}
void JsonWriter::value(std::uint64_t v) {
  before_value();
  out_ += std::to_string(v);
}
void JsonWriter::null() {
  before_value();
  out_ += "null";
}

// Short numeric arrays on one line.
void JsonWriter::number_array(const std::vector<double>& v) {
  before_value();
  out_.push_back('[');
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out_ += ", ";
    out_ += json_number(v[i]);
  }
  out_.push_back(']');
}

}  // namespace snarc::report::detail
