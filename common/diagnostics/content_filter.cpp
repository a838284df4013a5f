#include "common/diagnostics/content_filter.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace mf::diagnostics {

struct ContentFilter::Node {
  enum class Kind { kAnd, kOr, kNot, kCompare, kTruth } kind;
  std::shared_ptr<const Node> left, right;
  std::string field;
  std::string op;
  bool literal_is_text = false;
  std::string text;
  double number = 0;
};

namespace {
using Node = ContentFilter::Node;
using NodePtr = std::shared_ptr<const Node>;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  NodePtr parse() {
    NodePtr n = parse_or();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + s_.substr(pos_) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw FilterError("filter '" + s_ + "', at character " + std::to_string(pos_ + 1) + ": " + what);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool keyword(const char* word) {
    skip();
    const size_t n = std::char_traits<char>::length(word);
    if (lower(s_.substr(pos_, n)) != word) return false;
    if (pos_ + n < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_ + n])) || s_[pos_ + n] == '_'))
      return false;
    pos_ += n;
    return true;
  }
  NodePtr combine(Node::Kind kind, NodePtr l, NodePtr r) {
    auto n = std::make_shared<Node>();
    n->kind = kind;
    n->left = std::move(l);
    n->right = std::move(r);
    return n;
  }
  NodePtr parse_or() {
    NodePtr n = parse_and();
    while (keyword("or")) n = combine(Node::Kind::kOr, n, parse_and());
    return n;
  }
  NodePtr parse_and() {
    NodePtr n = parse_unary();
    while (keyword("and")) n = combine(Node::Kind::kAnd, n, parse_unary());
    return n;
  }
  NodePtr parse_unary() {
    if (keyword("not")) return combine(Node::Kind::kNot, parse_unary(), nullptr);
    skip();
    if (pos_ < s_.size() && s_[pos_] == '(') {
      ++pos_;
      NodePtr n = parse_or();
      skip();
      if (pos_ >= s_.size() || s_[pos_] != ')') fail("expected ')'");
      ++pos_;
      return n;
    }
    return parse_comparison();
  }
  std::string parse_field() {
    skip();
    const size_t start = pos_;
    while (pos_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[pos_])) || std::string_view("_.[]").find(s_[pos_]) != std::string_view::npos))
      ++pos_;
    if (pos_ == start) fail("expected a field name");
    return s_.substr(start, pos_ - start);
  }
  NodePtr parse_comparison() {
    auto n = std::make_shared<Node>();
    n->field = parse_field();
    skip();
    static const char* ops[] = {"==", "!=", "<>", "<=", ">=", "=", "<", ">"};
    for (const char* op : ops) {
      if (s_.compare(pos_, std::char_traits<char>::length(op), op) == 0) {
        n->op = op;
        pos_ += n->op.size();
        break;
      }
    }
    if (n->op.empty()) {
      n->kind = Node::Kind::kTruth;
      return n;
    }
    n->kind = Node::Kind::kCompare;
    if (n->op == "==") n->op = "=";
    if (n->op == "<>") n->op = "!=";
    parse_literal(*n);
    return n;
  }
  void parse_literal(Node& n) {
    skip();
    if (pos_ >= s_.size()) fail("expected a value after '" + n.op + "'");
    const char q = s_[pos_];
    if (q == '\'' || q == '"') {
      const size_t end = s_.find(q, pos_ + 1);
      if (end == std::string::npos) fail("unterminated text");
      n.literal_is_text = true;
      n.text = s_.substr(pos_ + 1, end - pos_ - 1);
      pos_ = end + 1;
      return;
    }
    if (keyword("true")) { n.number = 1; return; }
    if (keyword("false")) { n.number = 0; return; }
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    n.number = std::strtod(begin, &end);
    if (end == begin) fail("expected a number, 'text', true or false");
    pos_ += static_cast<size_t>(end - begin);
  }

  const std::string& s_;
  size_t pos_ = 0;
};

template <class T>
bool compare(const T& a, const std::string& op, const T& b) {
  if (op == "=") return a == b;
  if (op == "!=") return a != b;
  if (op == "<") return a < b;
  if (op == "<=") return a <= b;
  if (op == ">") return a > b;
  return a >= b;
}

bool evaluate(const Node& n, const Fields& sample) {
  switch (n.kind) {
    case Node::Kind::kAnd: return evaluate(*n.left, sample) && evaluate(*n.right, sample);
    case Node::Kind::kOr: return evaluate(*n.left, sample) || evaluate(*n.right, sample);
    case Node::Kind::kNot: return !evaluate(*n.left, sample);
    default: break;
  }
  const Field* f = find_field(sample, n.field);
  if (!f) return false;
  if (n.kind == Node::Kind::kTruth) return value_number(f->value) != 0;
  if (n.literal_is_text) return compare<std::string>(value_text(f->value), n.op, n.text);
  return compare<double>(value_number(f->value), n.op, n.number);
}

void collect_fields(const Node& n, std::vector<std::string>& out) {
  if (n.left) collect_fields(*n.left, out);
  if (n.right) collect_fields(*n.right, out);
  if (!n.field.empty()) out.push_back(n.field);
}

}  // namespace

ContentFilter::ContentFilter(const std::string& expression) : expression_(expression) {
  if (expression.find_first_not_of(" \t") == std::string::npos) return;
  root_ = Parser(expression_).parse();
}

bool ContentFilter::matches(const Fields& sample) const { return !root_ || evaluate(*root_, sample); }

std::vector<std::string> ContentFilter::unknown_fields(const Fields& sample) const {
  std::vector<std::string> used, unknown;
  if (root_) collect_fields(*root_, used);
  for (const std::string& f : used)
    if (!find_field(sample, f) && std::find(unknown.begin(), unknown.end(), f) == unknown.end()) unknown.push_back(f);
  return unknown;
}

}  // namespace mf::diagnostics
