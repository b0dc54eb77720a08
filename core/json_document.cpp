#include "core/json_document.h"

#include "core/printable_excerpt.h"

#include <utility>
#include <vector>

namespace nf {
namespace {

// nlohmann's "[json.exception.parse_error.101] " tag means nothing to a user, and its
// "last read" echo can quote a whole megabyte of an unterminated string of arbitrary bytes.
std::string cleanParseMessage(std::string what) {
    constexpr std::size_t kMaxShown = 160;
    if (auto close = what.find("] "); what.rfind("[json.exception", 0) == 0 && close != std::string::npos)
        what.erase(0, close + 2);
    if (what.size() > kMaxShown) what = what.substr(0, kMaxShown) + "...";
    for (char& c : what)  // the echo holds raw input bytes, possibly broken UTF-8
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) c = '?';
    return what;
}

// Builds the document from SAX events for two reasons: an error can then name the field the
// parser was in (nlohmann's own "number overflow" message only gives a byte offset), and the
// nesting depth is bounded (copying or dumping a value recurses once per level, so a
// megabyte of '[' kept as an unknown key would otherwise overflow the stack).
template <class Json>
class DocumentBuilder final : public nlohmann::json_sax<Json> {
public:
    using number_integer_t = typename Json::number_integer_t;
    using number_unsigned_t = typename Json::number_unsigned_t;
    using number_float_t = typename Json::number_float_t;
    using string_t = typename Json::string_t;
    using binary_t = typename Json::binary_t;
    bool null() override { return put(Json(nullptr)); }
    bool boolean(bool v) override { return put(Json(v)); }
    bool number_integer(number_integer_t v) override { return put(Json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return put(Json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return put(Json(v)); }
    bool string(string_t& v) override { return put(Json(std::move(v))); }
    bool binary(binary_t& v) override { return put(Json::binary(std::move(v))); }
    bool start_object(std::size_t) override { return open(Json::object()); }
    bool key(string_t& k) override {
        Frame& top = frames_.back();
        if (top.container->contains(k)) {
            error_ = "duplicate key \"" + printable(k) + "\" in " + path(true);
            return false;
        }
        top.key = std::move(k);
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(Json::array()); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
        constexpr int kNumberOverflow = 406;
        error_ = ex.id == kNumberOverflow ? path() + ": not a finite number (" + cleanParseMessage(ex.what()) + ")"
                                          : "not valid JSON: " + cleanParseMessage(ex.what());
        return false;
    }

    Json& root() { return root_; }
    const std::string& error() const { return error_; }

private:
    static constexpr std::size_t kMaxDepth = 64;

    struct Frame {
        Json* container;  // stays valid: siblings are appended only after this one closes
        std::string key;  // current member, for objects
    };

    Json* place(Json&& v) {
        if (frames_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& top = frames_.back();
        if (top.container->is_array()) {
            top.container->push_back(std::move(v));
            return &top.container->back();
        }
        Json& slot = (*top.container)[top.key];
        slot = std::move(v);
        return &slot;
    }
    bool put(Json&& v) {
        place(std::move(v));
        return true;
    }
    bool open(Json&& v) {
        if (frames_.size() >= kMaxDepth) {
            error_ = path() + ": nested deeper than " + std::to_string(kMaxDepth) + " levels";
            return false;
        }
        frames_.push_back({place(std::move(v)), {}});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return true;
    }

    // The path of the value being parsed, as the field checks spell it: harmonics[2].sin.
    // objectOnly: the path of the innermost object itself (harmonics[2]), not of its member.
    std::string path(bool objectOnly = false) const {
        constexpr std::size_t kMaxShown = 100;
        std::string p = !frames_.empty() && frames_.front().container->is_array() ? "top level" : "";
        const std::size_t depth = objectOnly && !frames_.empty() ? frames_.size() - 1 : frames_.size();
        for (std::size_t i = 0; i < depth && p.size() <= kMaxShown; ++i) {
            const Frame& f = frames_[i];
            if (f.container->is_array()) {
                std::size_t n = f.container->size();
                bool innermost = i + 1 == frames_.size();  // outer arrays hold the open child last
                // Appended piecewise: "[" + std::to_string(...) trips a GCC 12 -Wrestrict
                // false positive at -O3.
                p += '[';
                p += std::to_string(innermost || n == 0 ? n : n - 1);
                p += ']';
            } else {
                if (!p.empty()) p += '.';
                p += printable(f.key);
            }
        }
        if (p.size() > kMaxShown) p = p.substr(0, kMaxShown) + "...";
        return p.empty() ? "top level" : p;
    }

    // Keys come from the file and may hold decoded control characters or be huge.
    static std::string printable(const std::string& key) { return printableExcerpt(key, 43, NonAscii::Keep); }

    Json root_;
    std::vector<Frame> frames_;
    std::string error_;
};

template <class Json>
std::string parse(const std::string& text, Json& doc) {
    DocumentBuilder<Json> builder;
    bool ok = false;
    try {
        ok = Json::sax_parse(text, &builder);
    } catch (const nlohmann::detail::exception& ex) {
        return "not valid JSON: " + cleanParseMessage(ex.what());
    }
    if (!ok) return builder.error().empty() ? "not valid JSON" : builder.error();
    doc = std::move(builder.root());
    return {};
}

}  // namespace

std::string parseJsonDocument(const std::string& text, nlohmann::json& doc) { return parse(text, doc); }
std::string parseJsonDocument(const std::string& text, nlohmann::ordered_json& doc) { return parse(text, doc); }

}  // namespace nf
