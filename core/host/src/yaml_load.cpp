// Reading YAML text into a YamlDoc within stated limits: every YAML input of lithe (specs,
// --set and --param values, category tables, a results folder's spec.yaml) comes through here.
#include <yaml-cpp/eventhandler.h>

#include <fstream>
#include <map>
#include <sstream>

#include "lithe/host/yaml_params.h"

namespace lithe::host {

namespace {

SourceLocation at(const std::string& file, const YAML::Mark& m) {
  return SourceLocation{file, m.line + 1, m.column + 1};
}

// A first pass over the parser's events, before yaml-cpp builds nodes: it counts the values the
// document holds once every alias is expanded and refuses a second document. yaml-cpp shares an
// aliased node rather than copying it, so building is cheap, but every walk over the tree
// (duplicate keys, the spec reader) visits each alias in full: ten levels of ten aliases
// ("billion laughs") are 10^10 values from a few hundred bytes.
class ExpansionBound : public YAML::EventHandler {
 public:
  explicit ExpansionBound(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw SpecError(at(file_, mark), "",
                      "a second YAML document starts here; lithe reads one document per file: "
                      "remove the '---' line and what follows, or move it to a file of its own");
  }
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { anchor_name_ = name; }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    // The parser has refused an alias of an anchor not yet defined.
    const Anchor& a = anchors_.at(anchor);
    if (a.open)
      throw SpecError(at(file_, mark), "",
                      "the alias *" + a.name + " here is inside the node &" + a.name +
                          " it names: the document would contain itself");
    add(mark, a.values, a.name);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  struct Anchor {
    std::string name;
    uint64_t values = 0;  // of the anchored node, its aliases expanded
    bool open = false;    // its list or mapping is still being read
  };

  // Both terms are at most kMaxYamlValues, so the sum cannot overflow.
  void add(const YAML::Mark& mark, uint64_t values, const std::string& alias) {
    values_ += values;
    if (values_ <= kMaxYamlValues) return;
    throw SpecError(
        at(file_, mark), "",
        (alias.empty() ? std::string("here") : "the alias *" + alias + " here") +
            " makes the document hold more than " + std::to_string(kMaxYamlValues) +
            " values once aliases are expanded, the most lithe reads (aliases of aliases grow "
            "exponentially)");
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1, "");
    if (anchor != YAML::NullAnchor) anchors_[anchor] = Anchor{anchor_name_, 1};
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1, "");
    open_.push_back({anchor, values_ - 1});
    if (anchor != YAML::NullAnchor) anchors_[anchor] = Anchor{anchor_name_, 0, true};
  }
  void close() {
    const Open o = open_.back();
    open_.pop_back();
    if (o.anchor != YAML::NullAnchor) {
      Anchor& a = anchors_.at(o.anchor);
      a.values = values_ - o.start;
      a.open = false;
    }
  }

  struct Open {
    YAML::anchor_t anchor;
    uint64_t start;  // values_ before the collection began
  };
  const std::string& file_;
  int documents_ = 0;
  uint64_t values_ = 0;
  std::string anchor_name_;
  std::map<YAML::anchor_t, Anchor> anchors_;
  std::vector<Open> open_;
};

// yaml-cpp keeps every pair of a mapping with a repeated key and answers lookups with the
// first: a second `seed:` would be ignored without a word.
void check_duplicate_keys(const YamlDoc& doc, const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      check_duplicate_keys(doc, node[i], path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (kv.first.IsScalar()) {
      auto [it, fresh] = seen.emplace(key, kv.first);
      if (!fresh)
        throw SpecError(
            location(doc, kv.first), key_path,
            "duplicate key (first on line " + std::to_string(location(doc, it->second).line) + ")");
    }
    check_duplicate_keys(doc, kv.second, key_path);
  }
}

}  // namespace

YamlDoc load_yaml_string(const std::string& text, const std::string& file) {
  if (text.size() > kMaxYamlBytes)
    throw SpecError(SourceLocation{file, 0, 0}, "",
                    std::to_string(text.size()) + " bytes of YAML; lithe reads at most " +
                        std::to_string(kMaxYamlBytes) + " bytes");
  YamlDoc doc{file, {}, {}};
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    ExpansionBound bound(file);
    while (parser.HandleNextDocument(bound)) {
    }
    doc.root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw SpecError(at(file, e.mark), "",
                    "nested too deeply: the YAML reader stops at " + std::to_string(kMaxYamlDepth) +
                        " levels of lists and mappings");
  } catch (const YAML::Exception& e) {
    throw SpecError(at(file, e.mark), "", "YAML syntax error: " + e.msg);
  }
  check_duplicate_keys(doc, doc.root, "");
  return doc;
}

YamlDoc load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(SourceLocation{path, 0, 0}, "", "cannot read the file");
  // Read at most one byte past the limit: /dev/zero or a growing file must not fill memory.
  std::string text(kMaxYamlBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw SpecError(SourceLocation{path, 0, 0}, "", "cannot read the file");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxYamlBytes)
    throw SpecError(SourceLocation{path, 0, 0}, "",
                    "larger than " + std::to_string(kMaxYamlBytes) +
                        " bytes, the most lithe reads of a YAML file (is it the right file?)");
  return load_yaml_string(text, path);
}

}  // namespace lithe::host
