// The three ROS 2 messages against the flat Sample (sample.hpp, Layout in options.hpp).
#include "dds/codec.hpp"

#include <string>
#include <vector>

#include "ros2_msgs.h"
#include "ros2_msgsPubSubTypes.h"

namespace pneuma::dds {

namespace {

constexpr std::int64_t kNsPerS = 1000000000;

// builtin_interfaces/Time: sec rounds towards −∞ so that nanosec stays in [0, 1e9).
void put_stamp(std_msgs::msg::dds_::Header_& h, std::int64_t ns, const std::string& frame) {
  std::int64_t sec = ns / kNsPerS, rem = ns % kNsPerS;
  if (rem < 0) {
    rem += kNsPerS;
    --sec;
  }
  h.stamp().sec(static_cast<std::int32_t>(sec));
  h.stamp().nanosec(static_cast<std::uint32_t>(rem));
  h.frame_id(frame);
}
std::int64_t get_stamp(const std_msgs::msg::dds_::Header_& h) {
  return static_cast<std::int64_t>(h.stamp().sec()) * kNsPerS + h.stamp().nanosec();
}

std::vector<std::string> joint_names(const Layout& l) {
  std::vector<std::string> names;
  std::string cur;
  for (char ch : l.names + ",") {
    if (ch == ',') {
      const auto b = cur.find_first_not_of(' '), e = cur.find_last_not_of(' ');
      if (b != std::string::npos) names.push_back(cur.substr(b, e - b + 1));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  for (std::uint32_t i = static_cast<std::uint32_t>(names.size()); i < l.size; ++i)
    names.push_back("joint" + std::to_string(i));
  names.resize(l.size);
  return names;
}

class ArrayCodec final : public Codec {
 public:
  explicit ArrayCodec(const Layout& l) : l_(l) {
    std_msgs::msg::dds_::MultiArrayDimension_ d;
    d.label(l.label);
    d.size(l.size);
    d.stride(l.size);
    m_.layout().dim({d});
    m_.layout().data_offset(0);
    m_.data().resize(l.size);
  }
  eprosima::fastdds::dds::TypeSupport type_support() const override {
    return eprosima::fastdds::dds::TypeSupport(new std_msgs::msg::dds_::Float64MultiArray_PubSubType());
  }
  void* message() override { return &m_; }
  void encode(const Sample& s) override { m_.data().assign(s.v, s.v + l_.size); }
  bool decode(Sample& s) const override {
    // A layout other than one dimension of our size is accepted: ROS 2 publishers often
    // leave it empty; what must match is the number of values.
    if (m_.data().size() != l_.size) return false;
    s.stamp_ns = 0;
    s.count = l_.size;
    for (std::uint32_t i = 0; i < l_.size; ++i) s.v[i] = m_.data()[i];
    return true;
  }

 private:
  Layout l_;
  std_msgs::msg::dds_::Float64MultiArray_ m_;
};

class JointStateCodec final : public Codec {
 public:
  explicit JointStateCodec(const Layout& l) : l_(l) {
    m_.name(joint_names(l));
    m_.position().resize(l.size);
    if (l.velocity) m_.velocity().resize(l.size);
    if (l.effort) m_.effort().resize(l.size);
  }
  eprosima::fastdds::dds::TypeSupport type_support() const override {
    return eprosima::fastdds::dds::TypeSupport(new sensor_msgs::msg::dds_::JointState_PubSubType());
  }
  void* message() override { return &m_; }
  void encode(const Sample& s) override {
    put_stamp(m_.header(), s.stamp_ns, l_.frame_id);
    const double* p = s.v;
    m_.position().assign(p, p + l_.size);
    p += l_.size;
    if (l_.velocity) {
      m_.velocity().assign(p, p + l_.size);
      p += l_.size;
    }
    if (l_.effort) m_.effort().assign(p, p + l_.size);
  }
  bool decode(Sample& s) const override {
    const std::size_t n = l_.size;
    if (m_.position().size() != n || (l_.velocity && m_.velocity().size() != n) ||
        (l_.effort && m_.effort().size() != n))
      return false;
    s.stamp_ns = get_stamp(m_.header());
    s.count = l_.values();
    double* p = s.v;
    for (double x : m_.position()) *p++ = x;
    if (l_.velocity)
      for (double x : m_.velocity()) *p++ = x;
    if (l_.effort)
      for (double x : m_.effort()) *p++ = x;
    return true;
  }

 private:
  Layout l_;
  sensor_msgs::msg::dds_::JointState_ m_;
};

class WrenchCodec final : public Codec {
 public:
  explicit WrenchCodec(const Layout& l) : l_(l) {}
  eprosima::fastdds::dds::TypeSupport type_support() const override {
    return eprosima::fastdds::dds::TypeSupport(new geometry_msgs::msg::dds_::WrenchStamped_PubSubType());
  }
  void* message() override { return &m_; }
  void encode(const Sample& s) override {
    put_stamp(m_.header(), s.stamp_ns, l_.frame_id);
    auto& f = m_.wrench().force();
    auto& t = m_.wrench().torque();
    f.x(s.v[0]), f.y(s.v[1]), f.z(s.v[2]);
    t.x(s.v[3]), t.y(s.v[4]), t.z(s.v[5]);
  }
  bool decode(Sample& s) const override {
    s.stamp_ns = get_stamp(m_.header());
    s.count = 6;
    const auto& f = m_.wrench().force();
    const auto& t = m_.wrench().torque();
    const double v[6] = {f.x(), f.y(), f.z(), t.x(), t.y(), t.z()};
    for (int i = 0; i < 6; ++i) s.v[i] = v[i];
    return true;
  }

 private:
  Layout l_;
  geometry_msgs::msg::dds_::WrenchStamped_ m_;
};

}  // namespace

const char* wire_type_name(Message m) {
  switch (m) {
    case Message::joint_state:
      return "sensor_msgs::msg::dds_::JointState_";
    case Message::wrench_stamped:
      return "geometry_msgs::msg::dds_::WrenchStamped_";
    case Message::float64_array:
      break;
  }
  return "std_msgs::msg::dds_::Float64MultiArray_";
}

std::unique_ptr<Codec> make_codec(const Layout& layout) {
  switch (layout.message) {
    case Message::joint_state:
      return std::make_unique<JointStateCodec>(layout);
    case Message::wrench_stamped:
      return std::make_unique<WrenchCodec>(layout);
    case Message::float64_array:
      break;
  }
  return std::make_unique<ArrayCodec>(layout);
}

std::string dds_topic_name(const std::string& ros_name, std::string* why) {
  auto fail = [&](const char* w) {
    if (why != nullptr) *why = w;
    return std::string();
  };
  std::string n = ros_name;
  if (!n.empty() && n[0] == '/') n.erase(0, 1);
  if (n.empty()) return fail("a ROS 2 topic name is not empty");
  if (n.back() == '/') return fail("a ROS 2 topic name does not end with '/'");
  bool token_start = true;
  for (char ch : n) {
    const bool alpha = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
    const bool digit = ch >= '0' && ch <= '9';
    if (ch == '/') {
      if (token_start) return fail("a ROS 2 topic name has no empty token (\"//\")");
      token_start = true;
      continue;
    }
    if (!alpha && !digit) return fail("a ROS 2 topic name holds letters, digits, '_' and '/' only");
    if (token_start && digit) return fail("a token of a ROS 2 topic name does not start with a digit");
    token_start = false;
  }
  return "rt/" + n;
}

namespace {
// A ROS 2 name token: letters, digits and '_', not starting with a digit; "" if it is one.
const char* token_error(const std::string& t) {
  if (t.empty()) return "it has an empty token (\"//\", or a trailing '/')";
  if (t[0] >= '0' && t[0] <= '9') return "a token does not start with a digit";
  for (char ch : t)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_'))
      return "it holds letters, digits, '_' and '/' only";
  return "";
}
}  // namespace

NodeName ros_node_name(const std::string& text, std::string* why) {
  auto fail = [&](const std::string& w) {
    if (why != nullptr) *why = w;
    return NodeName{"", ""};
  };
  if (text.find("//") != std::string::npos) return fail("it has an empty token (\"//\")");
  const auto slash = text.rfind('/');
  NodeName n;
  n.name = slash == std::string::npos ? text : text.substr(slash + 1);
  n.ns = slash == std::string::npos || slash == 0 ? "/" : text.substr(0, slash);
  if (n.ns[0] != '/') n.ns = "/" + n.ns;
  if (const char* e = token_error(n.name); *e != '\0') return fail(std::string("the node name: ") + e);
  if (n.ns != "/") {
    std::string rest = n.ns.substr(1);
    for (std::size_t b = 0;;) {
      const auto e = rest.find('/', b);
      if (const char* err = token_error(rest.substr(b, e == std::string::npos ? e : e - b)); *err != '\0')
        return fail(std::string("the namespace: ") + err);
      if (e == std::string::npos) break;
      b = e + 1;
    }
  }
  return n;
}

}  // namespace pneuma::dds
