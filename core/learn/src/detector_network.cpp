#include "detector_network.h"

#include <cmath>
#include <mutex>
#include <sstream>
#include <vector>

namespace shr::detail {

namespace {

// Writes TorchScript lines and registers the parameters they use on the module.
class ScriptWriter {
 public:
  explicit ScriptWriter(torch::jit::Module& m) : m_(m) {}

  // `out = relu(bn(conv(in)))`, kxk, stride s; `relu` false leaves the BN output.
  void conv(const std::string& out, const std::string& in, int cin, int cout, int s = 1,
            int k = 3, bool relu = true) {
    const std::string p = param("w", torch::randn({cout, cin, k, k}) * std::sqrt(2.0 / (cin * k * k)));
    body_ << "    " << out << " = torch.conv2d(" << in << ", self." << p << ", None, [" << s << ", "
          << s << "], [" << k / 2 << ", " << k / 2 << "])\n";
    batch_norm(out, cout, relu);
  }
  // A stride-2 4x4 deconvolution (doubles the size), BN and ReLU.
  void deconv(const std::string& out, const std::string& in, int cin, int cout) {
    const std::string p = param("w", torch::randn({cin, cout, 4, 4}) * std::sqrt(2.0 / (cin * 4)));
    body_ << "    " << out << " = torch.conv_transpose2d(" << in << ", self." << p
          << ", None, [2, 2], [1, 1])\n";
    batch_norm(out, cout, true);
  }
  // The 1x1 heatmap head (with a bias, no normalisation), starting near zero: maps are mostly
  // background, and a head of Kaiming scale starts ~10^3 times the target's loss away.
  void head(const std::string& out, const std::string& in, int cin, int maps) {
    const std::string w = param("w", torch::randn({maps, cin, 1, 1}) * (0.01 / std::sqrt(cin)));
    const std::string b = param("b", torch::zeros({maps}));
    body_ << "    " << out << " = torch.conv2d(" << in << ", self." << w << ", self." << b << ")\n";
  }
  // A residual block: two 3x3 convolutions, a 1x1 projection when the width changes.
  void residual(const std::string& out, const std::string& in, int cin, int cout) {
    const std::string t = out + "_t";
    conv(t, in, cin, cout);
    conv(t, t, cout, cout, 1, 3, false);
    std::string skip = in;
    if (cin != cout) conv(skip = out + "_p", in, cin, cout, 1, 1, false);
    line(out + " = torch.relu(" + t + " + " + skip + ")");
  }
  void line(const std::string& code) { body_ << "    " << code << "\n"; }
  std::string take() {
    std::string s = body_.str();
    body_.str("");
    return s;
  }

 private:
  std::string param(const std::string& kind, const torch::Tensor& value) {
    const std::string name = kind + std::to_string(count_++);
    m_.register_parameter(name, value, false);
    return name;
  }
  void batch_norm(const std::string& x, int channels, bool relu) {
    const std::string g = param("g", torch::ones({channels})), b = param("b", torch::zeros({channels}));
    const std::string n = "bn" + std::to_string(count_++);
    m_.register_buffer(n + "_mean", torch::zeros({channels}));
    m_.register_buffer(n + "_var", torch::ones({channels}));
    body_ << "    " << x << " = torch.batch_norm(" << x << ", self." << g << ", self." << b
          << ", self." << n << "_mean, self." << n << "_var, self.training, 0.1, 1e-5, False)\n";
    if (relu) body_ << "    " << x << " = torch.relu(" << x << ")\n";
  }

  torch::jit::Module& m_;
  std::ostringstream body_;
  int count_ = 0;
};

// The weights are drawn from libtorch's one global generator, seeded here: networks made at
// once on two threads (the ranks of a test) would draw from it in turn.
std::mutex generator;

torch::jit::Module new_module(const std::string& name, uint64_t seed) {
  torch::manual_seed(seed);
  torch::jit::Module m(name);
  m.register_attribute("training", c10::BoolType::get(), true);
  return m;
}

std::string pooled(const std::string& x) {
  return "torch.flatten(torch.adaptive_avg_pool2d(" + x + ", [4, 4]), 1)";
}

}  // namespace

torch::jit::Module make_fp_net(int w, uint64_t seed) {
  const std::lock_guard<std::mutex> lock(generator);
  torch::jit::Module m = new_module("FPNet", seed);
  m.register_attribute("feature_layer", c10::IntType::get(), 1);
  ScriptWriter s(m);
  s.conv("e80", "x", 3, w, 2);
  s.conv("e80", "e80", w, w);
  s.conv("e40", "e80", w, 2 * w, 2);
  s.conv("e40", "e40", 2 * w, 2 * w);
  s.conv("e20", "e40", 2 * w, 4 * w, 2);
  s.conv("e20", "e20", 4 * w, 4 * w);
  s.conv("b10", "e20", 4 * w, 8 * w, 2);
  s.conv("b10", "b10", 8 * w, 8 * w);
  s.conv("b10", "b10", 8 * w, 8 * w);
  s.deconv("d20", "b10", 8 * w, 4 * w);
  s.conv("d20", "d20 + e20", 4 * w, 4 * w);
  s.deconv("d40", "d20", 4 * w, 2 * w);
  s.conv("d40", "d40 + e40", 2 * w, 2 * w);
  s.deconv("d80", "d40", 2 * w, w);
  s.conv("d80", "d80 + e80", w, w);
  s.head("h", "d80", w, 19);
  const std::string layers = s.take();
  m.define("def layers(self, x):\n" + layers + "    return h, [" + pooled("e20") + ", " +
           pooled("b10") + ", " + pooled("d20") + ", " + pooled("d40") + "]\n"
           "def raw(self, x):\n"
           "    return self.layers(x)[0]\n"
           "def features(self, x):\n"
           "    return self.layers(x)[1]\n"
           "def forward(self, x):\n"
           "    h, f = self.layers(x)\n"
           "    return torch.clamp(h, 0.0, 1.0), f[self.feature_layer]\n");
  return m;
}

torch::jit::Module make_nfp_net(int w, uint64_t seed) {
  const std::lock_guard<std::mutex> lock(generator);
  torch::jit::Module m = new_module("NFPNet", seed);
  ScriptWriter s(m);
  s.conv("x80", "x", 3, w, 2);
  s.residual("x80", "x80", w, w);
  // Down: 2x2 max-pooling then a residual block widening the features; each scale keeps a
  // residual skip branch.
  s.residual("k80", "x80", w, w);
  s.line("x40 = torch.max_pool2d(x80, [2, 2])");
  s.residual("x40", "x40", w, 2 * w);
  s.residual("k40", "x40", 2 * w, 2 * w);
  s.line("x20 = torch.max_pool2d(x40, [2, 2])");
  s.residual("x20", "x20", 2 * w, 4 * w);
  s.residual("k20", "x20", 4 * w, 4 * w);
  s.line("x10 = torch.max_pool2d(x20, [2, 2])");
  s.residual("x10", "x10", 4 * w, 8 * w);
  s.residual("x10", "x10", 8 * w, 4 * w);
  // Up: nearest upsampling added to the skip branch, then a residual block narrowing it.
  s.line("u20 = torch.upsample_nearest2d(x10, [k20.size(2), k20.size(3)]) + k20");
  s.residual("u20", "u20", 4 * w, 2 * w);
  s.line("u40 = torch.upsample_nearest2d(u20, [k40.size(2), k40.size(3)]) + k40");
  s.residual("u40", "u40", 2 * w, w);
  s.line("u80 = torch.upsample_nearest2d(u40, [k80.size(2), k80.size(3)]) + k80");
  s.residual("u80", "u80", w, w);
  s.head("h", "u80", w, 21);
  m.define("def raw(self, x):\n" + s.take() + "    return h\n"
           "def forward(self, x):\n"
           "    return torch.clamp(self.raw(x), 0.0, 1.0)\n");
  return m;
}

}  // namespace shr::detail
