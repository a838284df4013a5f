#include "common/config/field_path.hpp"

#include <cctype>
#include <map>
#include <vector>

namespace mf::config {
namespace {

struct Token {
  enum Kind { kIdent, kValue, kColon, kOpen, kClose, kOther } kind;
  std::string text;
  int line;
  int column;
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  int column = 1;
  size_t i = 0;
  auto advance = [&](size_t n) {
    for (size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) { advance(1); continue; }
    if (c == '#') { while (i < text.size() && text[i] != '\n') advance(1); continue; }
    Token t{Token::kOther, std::string(1, c), line, column};
    if (c == '"' || c == '\'') {
      size_t j = i + 1;
      while (j < text.size() && text[j] != c && text[j] != '\n') j += (text[j] == '\\') ? 2 : 1;
      t.kind = Token::kValue;
      t.text = std::string(text.substr(i, j - i + 1));
      advance(j - i + 1);
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      t.kind = Token::kIdent;
      t.text = std::string(text.substr(i, j - i));
      advance(j - i);
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
      size_t j = i + 1;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.' ||
                                  ((text[j] == '-' || text[j] == '+') && (text[j - 1] == 'e' || text[j - 1] == 'E'))))
        ++j;
      t.kind = Token::kValue;
      t.text = std::string(text.substr(i, j - i));
      advance(j - i);
    } else {
      if (c == ':') t.kind = Token::kColon;
      if (c == '{' || c == '<') t.kind = Token::kOpen;
      if (c == '}' || c == '>') t.kind = Token::kClose;
      advance(1);
    }
    tokens.push_back(std::move(t));
  }
  return tokens;
}

struct Scope {
  const google::protobuf::Descriptor* type;  // null inside an unknown field
  std::string path;
  std::map<std::string, int> repeats;
};

std::string child_path(Scope& scope, const std::string& name, bool count_repeat) {
  std::string path = scope.path.empty() ? name : scope.path + "." + name;
  const google::protobuf::FieldDescriptor* f = scope.type ? scope.type->FindFieldByName(name) : nullptr;
  if (f && f->is_repeated()) {
    const int index = count_repeat ? scope.repeats[name]++ : scope.repeats[name];
    path += "[" + std::to_string(index) + "]";
  }
  return path;
}

}  // namespace

std::string field_path_at(std::string_view text, const google::protobuf::Descriptor* root, int line, int column) {
  std::vector<Scope> stack{Scope{root, "", {}}};
  std::string field;  // the field whose statement is open at the position
  std::string name;   // identifier that may name a field
  bool expecting_value = false;
  for (const Token& t : tokenize(text)) {
    if (t.line > line || (t.line == line && t.column > column)) break;
    const bool at_error = t.line == line && t.column == column;
    switch (t.kind) {
      case Token::kIdent:
        if (expecting_value) {  // an enum value or a bare word as a value
          expecting_value = false;
          break;
        }
        name = t.text;
        field = child_path(stack.back(), name, false);
        break;
      case Token::kColon:
        expecting_value = true;
        break;
      case Token::kValue:
        expecting_value = false;
        break;
      case Token::kOpen: {
        if (at_error) break;
        Scope& scope = stack.back();
        const google::protobuf::FieldDescriptor* f = scope.type ? scope.type->FindFieldByName(name) : nullptr;
        const std::string path = child_path(scope, name, true);
        stack.push_back(Scope{f ? f->message_type() : nullptr, path, {}});
        field = path;
        expecting_value = false;
        break;
      }
      case Token::kClose:
        if (at_error) break;
        if (stack.size() > 1) {
          field = stack.back().path;
          stack.pop_back();
        }
        expecting_value = false;
        break;
      case Token::kOther:
        break;
    }
  }
  return field;
}

}  // namespace mf::config
