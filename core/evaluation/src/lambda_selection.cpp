#include "shr/evaluation/lambda_selection.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace shr {

namespace {

double dcg(const std::vector<size_t>& order, const std::vector<double>& gain) {
  double d = 0;
  for (size_t rank = 0; rank < order.size(); ++rank) d += gain[order[rank]] / std::log2(rank + 2.0);
  return d;
}

std::vector<size_t> descending(const std::vector<float>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] > v[b]; });
  return order;
}

// The stage's mean best t over images, from the per-image score parts.
using Parts = std::function<std::pair<float, float>(const HypothesisRecord&)>;
std::pair<float, int> mean_best_mix(const std::vector<ImageHypotheses>& images, const Parts& parts,
                                    float step) {
  double sum = 0;
  int n = 0;
  for (const ImageHypotheses& img : images) {
    std::vector<float> a, b, e;
    for (const HypothesisRecord& h : img) {
      const auto [pa, pb] = parts(h);
      a.push_back(pa), b.push_back(pb), e.push_back(h.nrme);
    }
    const float t = best_mix(a, b, e, step);
    if (t >= 0) sum += t, ++n;
  }
  return {n ? static_cast<float>(sum / n) : -1.0f, n};
}

}  // namespace

double ndcg(const std::vector<float>& score, const std::vector<float>& nrme) {
  if (score.size() != nrme.size())
    throw std::invalid_argument("ndcg: as many scores as errors are needed");
  if (nrme.empty()) return -1;
  const auto [lo, hi] = std::minmax_element(nrme.begin(), nrme.end());
  if (!(*hi > *lo)) return -1;
  std::vector<double> gain(nrme.size());
  for (size_t i = 0; i < nrme.size(); ++i) gain[i] = (*hi - nrme[i]) / (*hi - *lo);
  std::vector<float> ideal_key(nrme.size());
  for (size_t i = 0; i < nrme.size(); ++i) ideal_key[i] = -nrme[i];
  return dcg(descending(score), gain) / dcg(descending(ideal_key), gain);
}

float best_mix(const std::vector<float>& a, const std::vector<float>& b,
               const std::vector<float>& nrme, float step) {
  if (!(step > 0 && step <= 1)) throw std::invalid_argument("best_mix: step must be in (0, 1]");
  const int n = static_cast<int>(std::lround(1.0f / step));
  std::vector<double> value(n + 1);
  std::vector<float> mixed(a.size());
  for (int k = 0; k <= n; ++k) {
    const float t = static_cast<float>(k) / n;
    for (size_t i = 0; i < a.size(); ++i) mixed[i] = t * a[i] + (1 - t) * b[i];
    value[k] = ndcg(mixed, nrme);
    if (value[k] < 0) return -1;
  }
  const double top = *std::max_element(value.begin(), value.end());
  double sum = 0;
  int count = 0;
  for (int k = 0; k <= n; ++k) {
    if (value[k] >= top - 1e-12) sum += static_cast<double>(k) / n, ++count;
  }
  return static_cast<float>(sum / count);
}

LambdaSelection select_lambda(const std::vector<ImageHypotheses>& first,
                              const std::vector<ImageHypotheses>& second, float step) {
  LambdaSelection sel;
  const auto [l1, n1] = mean_best_mix(
      first, [](const HypothesisRecord& h) { return std::make_pair(h.s1, h.s3); }, step);
  if (n1 == 0) throw std::invalid_argument("lambda selection: no image orders its hypotheses");
  sel.stage1_lambda1 = l1, sel.stage1_images = n1;
  const float l3 = 1 - l1;
  const auto [share, n2] = mean_best_mix(
      second,
      // l1 by copy: C++17 lambdas cannot capture a structured binding (clang refuses it).
      [&, l1 = l1](const HypothesisRecord& h) { return std::make_pair(l1 * h.s1 + l3 * h.s3, h.s2); },
      step);
  if (n2 == 0) throw std::invalid_argument("lambda selection: no image orders its hypotheses");
  sel.stage2_share = share, sel.stage2_images = n2;
  sel.lambda1 = share * l1, sel.lambda3 = share * l3, sel.lambda2 = 1 - share;
  return sel;
}

double mean_ndcg(const std::vector<ImageHypotheses>& images, float lambda1, float lambda2,
                 float lambda3) {
  double sum = 0;
  int n = 0;
  for (const ImageHypotheses& img : images) {
    std::vector<float> s, e;
    for (const HypothesisRecord& h : img) {
      s.push_back(lambda1 * h.s1 + lambda2 * h.s2 + lambda3 * h.s3);
      e.push_back(h.nrme);
    }
    const double v = ndcg(s, e);
    if (v >= 0) sum += v, ++n;
  }
  return n ? sum / n : -1;
}

}  // namespace shr
