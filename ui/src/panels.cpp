#include "shr/ui/panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "shr/ui/colormap.h"
#include "shr/ui/commands.h"
#include "shr/ui/layers.h"
#include "shr/ui/overlay_renderer.h"
#include "shr/ui/review.h"

namespace shr::ui {

namespace {

ImVec4 color(const std::array<float, 3>& rgb) { return {rgb[0], rgb[1], rgb[2], 1.0f}; }

// A table whose fixed-fit columns take their texts' widths: the panel wraps text at its edge,
// and wrapping inside a cell would shrink the column to nothing frame by frame.
bool begin_fitted_table(const char* id, int columns, ImGuiTableFlags flags) {
  if (!ImGui::BeginTable(id, columns, flags)) return false;
  ImGui::PushTextWrapPos(-1.0f);
  return true;
}

void end_fitted_table() {
  ImGui::PopTextWrapPos();
  ImGui::EndTable();
}

std::string format_float(const char* format, float v) {
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// A titled section (ImGui 1.86 has no SeparatorText).
void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "%s", title);
  ImGui::Separator();
}

// The item width that leaves room for `label` after the widget: both end at the panel's edge,
// with or without its scroll bar (a fixed width cuts the label off there).
float width_leaving(const char* label) {
  return -(ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().ItemInnerSpacing.x);
}

// A legend entry: the marker as the renderer draws it, then its label.
void legend_marker(const std::array<float, 3>& rgb, MarkerShape shape, const char* label) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float r = 0.35f * ImGui::GetTextLineHeight();
  const ImVec2 c(p.x + r + 2, p.y + 0.5f * ImGui::GetTextLineHeight());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 col = ImGui::GetColorU32(color(rgb));
  switch (shape) {
    case MarkerShape::Disc:
      draw->AddCircleFilled(c, r, col, 16);
      break;
    case MarkerShape::Ring:
      draw->AddCircle(c, r, col, 16, 2.0f);
      break;
    case MarkerShape::Square:
      draw->AddRect({c.x - r, c.y - r}, {c.x + r, c.y + r}, col, 0, 0, 2.0f);
      break;
    case MarkerShape::Plus:
      draw->AddLine({c.x - r, c.y}, {c.x + r, c.y}, col, 2.0f);
      draw->AddLine({c.x, c.y - r}, {c.x, c.y + r}, col, 2.0f);
      break;
    case MarkerShape::Cross:
      draw->AddLine({c.x - r, c.y - r}, {c.x + r, c.y + r}, col, 2.0f);
      draw->AddLine({c.x - r, c.y + r}, {c.x + r, c.y - r}, col, 2.0f);
      break;
  }
  ImGui::Dummy(ImVec2(2 * r + 6, ImGui::GetTextLineHeight()));
  ImGui::SameLine();
  ImGui::TextUnformatted(label);
}

template <int N>
void visibility_line(const char* what, const std::optional<Visibility<N>>& v) {
  if (!v) {
    ImGui::Text("%s: visibility unknown", what);
    return;
  }
  int self = 0, external = 0;
  for (int i = 0; i < N; ++i) self += v->self_occluded[i], external += v->externally_occluded[i];
  ImGui::Text("%s: %d self-occluded, %d occluded of %d", what, self, external, N);
}

void sample_section(const PanelInput& in, const ViewState& view) {
  section("Sample");
  const Sample& s = in.scene.sample;
  ImGui::TextWrapped("%s", in.source.title().c_str());
  ImGui::Text("%d / %d  %s", view.nav.sample_index + 1, in.source.size(), s.id.c_str());
  if (s.image.empty()) return;
  ImGui::Text("image %dx%d, face ROI omega %.1f px", s.image.cols, s.image.rows, s.omega());
  if (const size_t faces = detected_landmark_boxes(s).size(); faces > 1)
    ImGui::TextWrapped("%zu faces found: a click in another's box registers it", faces);
  if (s.truth) {
    if (s.truth->pose) {
      ImGui::Text("pose yaw %.1f  pitch %.1f  roll %.1f", s.truth->pose->yaw, s.truth->pose->pitch,
                  s.truth->pose->roll);
    }
    float covered = 0;
    for (const Occluder& o : s.truth->occluders) covered += o.rect.area();
    ImGui::Text("occluders: %zu covering %.1f%% of the ROI", s.truth->occluders.size(),
                100.0f * covered / std::max(1.0f, s.roi.area()));
    visibility_line("FPs", s.truth->fp_visibility);
    visibility_line("NFPs", s.truth->nfp_visibility);
  }
  if (in.scene.mesh) {
    ImGui::TextWrapped("mesh: %s, %d vertices", in.scene.mesh->model_name.c_str(),
                       in.scene.mesh->vertex_count);
  }
  // Why there is no registration or true mesh: a photo with no face found says what to do.
  if (!in.scene.note.empty()) ImGui::TextWrapped("%s", in.scene.note.c_str());
}

void browse_section(const PanelInput& in, ViewState& view) {
  section("Browse");
  if (ImGui::Button("< prev")) apply(Command::PreviousSample, view, in.scene);
  ImGui::SameLine();
  if (ImGui::Button("next >")) apply(Command::NextSample, view, in.scene);
  ImGui::SameLine();
  int shown = view.nav.sample_index + 1;
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputInt("##index", &shown)) view.nav.sample_index = shown - 1;
  if (in.source.generator_config() || !ImGui::BeginListBox("##samples", ImVec2(-1, 110))) return;
  ImGuiListClipper clipper;
  clipper.Begin(in.source.size());
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      if (ImGui::Selectable(in.source.label(i).c_str(), i == view.nav.sample_index))
        view.nav.sample_index = i;
    }
  }
  ImGui::EndListBox();
}

void generator_section(SynthConfig& config, ViewState& view) {
  section("Generator");
  bool fixed = config.pose.fixed.has_value();
  bool edited = ImGui::Checkbox("fixed pose", &fixed);
  if (fixed && !config.pose.fixed) config.pose.fixed = Eigen::Vector3f::Zero();
  if (!fixed) config.pose.fixed.reset();
  if (config.pose.fixed) {
    Eigen::Vector3f& a = *config.pose.fixed;
    edited |= ImGui::SliderFloat("yaw", &a[0], -90.0f, 90.0f, "%.0f");
    edited |= ImGui::SliderFloat("pitch", &a[1], -30.0f, 30.0f, "%.0f");
    edited |= ImGui::SliderFloat("roll", &a[2], -30.0f, 30.0f, "%.0f");
  }
  float level = config.occlusion_levels.front() * 100.0f;
  if (ImGui::SliderFloat("occluded %", &level, 0.0f, 25.0f, "%.0f")) {
    config.occlusion_levels = {level / 100.0f};
    edited = true;
  }
  view.requests.reload |= edited;
}

void map_legend(const MapView& map) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(map.values, &lo, &hi);
  ImGui::TextWrapped("%s", map.label.c_str());
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetTextLineHeight();
  constexpr int kSteps = 32;
  for (int i = 0; i < kSteps; ++i) {
    const auto c = colormap((i + 0.5f) / kSteps);
    ImGui::GetWindowDrawList()->AddRectFilled({p.x + w * i / kSteps, p.y},
                                              {p.x + w * (i + 1) / kSteps, p.y + h},
                                              IM_COL32(c[0], c[1], c[2], 255));
  }
  ImGui::Dummy(ImVec2(w, h));
  ImGui::Text("%.3f", lo);
  ImGui::SameLine(w - ImGui::CalcTextSize("0.000").x);
  ImGui::Text("%.3f", hi);
}

// A value a plot marks across all moves (a baseline's, the best hypothesis's).
struct PlotReference {
  std::optional<float> value;
  ImU32 color;
  const char* name;
};
constexpr ImU32 kFpVisLine = IM_COL32(255, 170, 60, 255), kBestLine = IM_COL32(90, 230, 110, 255);

// A plot of one value per move: its range as value ticks on the left, the iterations' first
// moves numbered below, the reference values as lines (named top right), the shown move
// marked; clicking or dragging shows that move. The timeline is grouped as the protocol
// runs: a faint line where each SP's run starts, a brighter one where each iteration does.
void move_plot(const char* id, const char* label, const std::vector<float>& values,
               const std::vector<PlotReference>& references, float height, int run_length,
               int iteration_length, ViewState& view) {
  const int n = static_cast<int>(values.size());
  if (n < 2) return;
  const float line = ImGui::GetTextLineHeight();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x, left = ImGui::CalcTextSize("0.000").x + 4;
  const ImVec2 p0(at.x + left, at.y), p1(at.x + width, at.y + height);
  ImGui::InvisibleButton(id, ImVec2(width, height + line));
  float lo = FLT_MAX, hi = -FLT_MAX;  // over the finite values (an unfitted move is -inf)
  for (const float v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  for (const PlotReference& r : references)
    if (r.value) lo = std::min(lo, *r.value), hi = std::max(hi, *r.value);
  if (lo > hi) lo = hi = 0;
  const float pad = std::max(0.05f * (hi - lo), 1e-4f);
  lo -= pad, hi += pad;
  const auto x_of = [&](float m) { return p0.x + (p1.x - p0.x) * m / static_cast<float>(n - 1); };
  const auto y_of = [&](float v) {
    return std::clamp(p1.y - (p1.y - p0.y) * (v - lo) / (hi - lo), p0.y, p1.y);
  };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, p1, ImGui::GetColorU32(ImGuiCol_FrameBg));
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  for (const float v : {lo + pad, 0.5f * (lo + hi), hi - pad}) {  // the range and its middle
    char tick[16];
    std::snprintf(tick, sizeof tick, "%.3f", v);
    draw->AddText({at.x, y_of(v) - 0.5f * line}, text, tick);
    draw->AddLine({p0.x - 3, y_of(v)}, {p0.x, y_of(v)}, text);
  }
  for (int m = run_length; m < n && run_length > 0; m += run_length) {
    const bool iteration = iteration_length > 0 && m % iteration_length == 0;
    draw->AddLine({x_of(m), p0.y}, {x_of(m), p1.y},
                  iteration ? IM_COL32(255, 255, 255, 110) : IM_COL32(255, 255, 255, 40));
  }
  // Move numbers as --move counts them (1..n): the first, each iteration's first, the last.
  std::vector<int> numbered{0, n - 1};
  for (int m = iteration_length; m < n - 1 && iteration_length > 0; m += iteration_length)
    numbered.push_back(m);
  for (const int m : numbered) {
    const std::string number = std::to_string(m + 1);
    const float w = ImGui::CalcTextSize(number.c_str()).x;
    draw->AddText({std::clamp(x_of(m) - 0.5f * w, p0.x, p1.x - w), p1.y}, text, number.c_str());
  }
  std::vector<ImVec2> points(static_cast<size_t>(n));
  for (int m = 0; m < n; ++m) points[static_cast<size_t>(m)] = {x_of(m), y_of(values[m])};
  draw->AddPolyline(points.data(), n, ImGui::GetColorU32(ImGuiCol_PlotLines), 0, 1.0f);
  float name_x = p1.x - 2;
  for (auto r = references.rbegin(); r != references.rend(); ++r) {
    if (!r->value) continue;
    draw->AddLine({p0.x, y_of(*r->value)}, {p1.x, y_of(*r->value)}, r->color);
    name_x -= ImGui::CalcTextSize(r->name).x + 6;
    draw->AddText({name_x, p0.y}, r->color, r->name);
  }
  draw->AddText({p0.x + 3, p0.y}, ImGui::GetColorU32(ImGuiCol_Text), label);
  const float f = (ImGui::GetIO().MousePos.x - p0.x) / (p1.x - p0.x);
  const int under = std::clamp(static_cast<int>(std::lround(f * (n - 1))), 0, n - 1);
  if (ImGui::IsItemActive()) view.nav.move = under;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("move %d: %s %.4f", under + 1, label, values[under]);
  if (view.nav.move >= 0 && view.nav.move < n) {
    const float x = x_of(view.nav.move), y = y_of(values[static_cast<size_t>(view.nav.move)]);
    draw->AddLine({x, p0.y}, {x, p1.y}, IM_COL32(80, 160, 255, 255));
    draw->AddCircleFilled({x, y}, 3.5f, IM_COL32(255, 77, 191, 255));
  }
}

// One landmark's samples of τ: its centre value, then a cell per sample coloured by value on
// the maps' scale, outlined white where the bit is 1; the values below.
// τ as the policy got it before a move: a row of 20 FP bits per FP, then a row of 6 NFP bits
// per NFP beside it (white 1, dark 0; an occluded FP's row is all 0), then the z-scores.
void state_grid(const Eigen::VectorXf& tau) {
  if (tau.size() != kStateSize) return;
  const float cell = 3.0f;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const auto put = [&](float x, float y, bool on) {
    draw->AddRectFilled({x, y}, {x + cell - 1, y + cell - 1},
                        on ? IM_COL32(240, 240, 240, 255) : IM_COL32(60, 60, 70, 255));
  };
  for (int k = 0; k < kNumFPs; ++k)
    for (int i = 0; i < kFpDescriptorBits; ++i)
      put(p.x + cell * i, p.y + cell * k, tau[k * kFpDescriptorBits + i] > 0.5f);
  const float nfp_x = p.x + cell * (kFpDescriptorBits + 2);
  for (int k = 0; k < kNumNFPs; ++k)
    for (int i = 0; i < kNfpDescriptorBits; ++i)
      put(nfp_x + cell * i, p.y + cell * k, tau[kNumFPs * kFpDescriptorBits + k * kNfpDescriptorBits + i] > 0.5f);
  ImGui::Dummy(ImVec2(cell * (kFpDescriptorBits + 2 + kNfpDescriptorBits), cell * kNumNFPs));
  ImGui::SameLine();
  const int set = static_cast<int>((tau.head(kNumFPs * kFpDescriptorBits + kNumNFPs * kNfpDescriptorBits).array() > 0.5f).count());
  ImGui::TextWrapped("tau before this move: FP bits (19 x 20), NFP bits (21 x 6); %d of 506 set", set);
}

void landmark_details(const HypothesisOverlay& h, const LandmarkRef& l) {
  const DescriptorSamples& d = l.fp ? h.state.fps[l.index] : h.state.nfps[l.index];
  const float max = l.fp ? h.fp_max : h.nfp_max;
  ImGui::Text("%s", landmark_label(l).c_str());
  ImGui::Text("at (%.1f, %.1f), centre value %.3f", d.centre.x(), d.centre.y(), d.centre_value);
  if (!d.used) ImGui::TextDisabled("judged occluded: its bits are zeros in tau");
  const float cell = ImGui::GetTextLineHeight();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const int n = static_cast<int>(d.values.size()), per_row = 10;
  for (int i = 0; i < n; ++i) {
    const ImVec2 a(p.x + (cell + 2) * static_cast<float>(i % per_row),
                   p.y + (cell + 2) * static_cast<float>(i / per_row));
    const auto c = colormap(d.values[i] / max);
    draw->AddRectFilled(a, {a.x + cell, a.y + cell}, IM_COL32(c[0], c[1], c[2], 255));
    if (d.bits[i] > 0.5f) draw->AddRect(a, {a.x + cell, a.y + cell}, IM_COL32(255, 255, 255, 255), 0, 0, 2);
  }
  ImGui::Dummy(ImVec2((cell + 2) * per_row, (cell + 2) * static_cast<float>((n + per_row - 1) / per_row)));
  std::string bits;
  for (int i = 0; i < n; ++i) bits += d.bits[i] > 0.5f ? '1' : '0';
  ImGui::Text("bits %s", bits.c_str());
  std::string values;
  for (int i = 0; i < n; ++i) {
    char v[16];
    std::snprintf(v, sizeof v, "%s%.2f", i % per_row ? " " : (i ? "\n" : ""), d.values[i]);
    values += v;
  }
  ImGui::TextUnformatted(values.c_str());
}

// The what-if's score and error against the trace's hypothesis it started from.
void what_if_lines(const PanelInput& in, ViewState& view) {
  const HypothesisOverlay& h = *in.hypothesis;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
  if (!h.valid) {
    ImGui::TextWrapped("what-if: fewer than 4 points left, no pose can be fitted");
  } else {
    if (h.nrme) {
      ImGui::Text("what-if: s %.4f  NRME %.4f", h.score.s, *h.nrme);
    } else {
      ImGui::Text("what-if: s %.4f", h.score.s);
    }
    ImGui::Text("  (s1 %.3f  s2 %.3f  s3 %.3f)", h.score.s1, h.score.s2, h.score.s3);
  }
  ImGui::PopStyleColor();
  if (ImGui::SmallButton("drop the what-if (Backspace)")) apply(Command::ClearWhatIf, view, in.scene);
}

// A move against the hypothesis before it (Δs of each term), and the policy's probabilities
// beside the score each of the four moves would have given: the chosen one and the best
// (what greedy would take) marked.
void move_explanation(const HypothesisOverlay& h, const Move& m) {
  const MoveAlternatives& a = h.move->alternatives;
  const AlignmentScore& b = a.before.score;
  ImGui::Text("ds %+.4f (s1 %+.3f s2 %+.3f s3 %+.3f)", h.score.s - b.s, h.score.s1 - b.s1,
              h.score.s2 - b.s2, h.score.s3 - b.s3);
  const int best = static_cast<int>(a.best()), chosen = static_cast<int>(m.action);
  if (!begin_fitted_table("alternatives", 5, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg))
    return;
  for (const char* c : {"move", "p", "s after", "ds", ""}) ImGui::TableSetupColumn(c);
  ImGui::TableHeadersRow();
  for (int i = 0; i < kNumActions; ++i) {
    const ScoredPose& after = a.after[static_cast<size_t>(i)];
    ImGui::TableNextRow();
    if (i == chosen) ImGui::PushStyleColor(ImGuiCol_Text, color(kMovingSpColor));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(action_name(static_cast<Action>(i)));
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", m.probabilities[static_cast<size_t>(i)]);
    ImGui::TableNextColumn();
    if (after.valid) {
      ImGui::Text("%.4f", after.score.s);
      ImGui::TableNextColumn();
      ImGui::Text("%+.4f", after.score.s - b.s);
    } else {
      ImGui::TextDisabled("no pose");
      ImGui::TableNextColumn();
    }
    ImGui::TableNextColumn();
    if (i == chosen) ImGui::TextUnformatted(i == best ? "chosen, best" : "chosen");
    if (i == chosen) ImGui::PopStyleColor();
    if (i == best && i != chosen) ImGui::TextColored(ImVec4(0.35f, 0.9f, 0.43f, 1), "best");
  }
  end_fitted_table();
}

void registration_section(const PanelInput& in, ViewState& view) {
  const Scene& scene = in.scene;
  const Registration& r = *scene.registration;
  const Trace& t = r.trace;
  section(("Registration (SHR, " + t.policy + " policy)").c_str());
  int policy = static_cast<int>(view.nav.policy);
  ImGui::SetNextItemWidth(120);
  if (ImGui::Combo("policy (P): register again", &policy, "network\0greedy\0random\0"))
    view.nav.policy = static_cast<PolicyKind>(policy);
  const int n = static_cast<int>(t.moves.size());
  const int visible = static_cast<int>(std::count(t.visible.begin(), t.visible.end(), true));
  ImGui::Text("%d of 19 FPs judged visible; SPs by %s", visible, t.init.method.c_str());
  ImGui::Text("s: FP(All) %.3f  FP(Vis) %.3f  best %.3f", t.fp_all.score.s, t.fp_vis.score.s,
              t.best.score.s);
  if (ImGui::Button("|<")) apply(Command::InitialHypothesis, view, scene);
  ImGui::SameLine();
  if (ImGui::Button("<")) apply(Command::PreviousMove, view, scene);
  ImGui::SameLine();
  if (ImGui::Button(">")) apply(Command::NextMove, view, scene);
  ImGui::SameLine();
  if (ImGui::Button("best")) apply(Command::BestHypothesis, view, scene);
  ImGui::SameLine();
  if (ImGui::Button(view.playback.playing ? "||" : "play")) apply(Command::TogglePlay, view, scene);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  // 0 the reference hypothesis shown (initial or a baseline), then moves 1..n as --move counts.
  int shown = std::max(0, view.nav.move + 1);
  const char* shown_format = shown == 0 ? reference_name(view.nav.move) : "move %d";
  if (ImGui::SliderInt("##move", &shown, 0, n, shown_format)) view.nav.move = shown - 1;
  if (ImGui::Button("FP(All)")) apply(Command::FpAllHypothesis, view, scene);
  ImGui::SameLine();
  if (ImGui::Button("FP(Vis)")) apply(Command::FpVisHypothesis, view, scene);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(width_leaving("moves / s"));
  ImGui::SliderFloat("moves / s", &view.playback.speed, 1.0f, 240.0f, "%.0f",
                     ImGuiSliderFlags_Logarithmic);
  // s (and NRME, with ground truth) over the moves, the current one marked; a click jumps.
  std::vector<float> s(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) s[static_cast<size_t>(i)] = t.moves[static_cast<size_t>(i)].score.s;
  const int run = n > 0 ? t.moves.back().step : 0;
  const int iteration = run * static_cast<int>(t.sp_fps.size());
  move_plot("##s", "s", s,
            {{t.fp_vis.score.s, kFpVisLine, "FP(Vis)"}, {t.best.score.s, kBestLine, "best"}}, 56,
            run, iteration, view);
  const std::vector<float>& nrme = r.figures.move_nrme;
  if (!nrme.empty()) {
    move_plot("##nrme", "NRME", nrme,
              {{r.figures.fp_vis.nrme, kFpVisLine, "FP(Vis)"}, {r.figures.best.nrme, kBestLine, "best"}},
              44, run, iteration, view);
  }
  if (view.nav.what_if && in.hypothesis) what_if_lines(in, view);
  if (view.nav.move < 0) {
    const ScoredPose& ref = reference_hypothesis(t, view.nav.move);
    const std::optional<float>& e = reference_figures(r.figures, view.nav.move).nrme;
    if (!ref.valid) {
      ImGui::TextWrapped("%s: no pose, %s (the initial hypothesis is shown)",
                         reference_name(view.nav.move), unfitted_reason(ref));
    } else if (e) {
      ImGui::Text("%s: s %.4f  NRME %.4f", reference_name(view.nav.move), ref.score.s, *e);
    } else {
      ImGui::Text("%s: s %.4f", reference_name(view.nav.move), ref.score.s);
    }
    if (ref.fallback) ImGui::TextDisabled("FP(All)'s pose: %s", unfitted_reason(ref));
    return;
  }
  const Move& m = t.moves[static_cast<size_t>(view.nav.move)];
  ImGui::Text("iteration %d, SP %d (FP %d), step %d: %s", m.iteration + 1, m.sp + 1,
              t.sp_fps[static_cast<size_t>(m.sp)], m.step, action_name(m.action));
  if (m.skipped) {
    ImGui::TextDisabled("skipped: its points are degenerate (nearly coplanar or collinear), no pose");
  } else {
    ImGui::Text("s %.4f (%.3f %.3f %.3f) reward %+.4f", m.score.s, m.score.s1, m.score.s2,
                m.score.s3, m.reward);
  }
  if (in.hypothesis && in.hypothesis->move && !view.nav.what_if) move_explanation(*in.hypothesis, m);
  if (!nrme.empty()) ImGui::Text("NRME %.4f", nrme[static_cast<size_t>(view.nav.move)]);
  state_grid(m.state);
}

// Each FP's visibility features, the classifier's ratio p(occluded) / p(visible), what it
// says, and the truth where known (visible, self-occluded, under a patch); disagreements red.
void visibility_section(const PanelInput& in, ViewState& view) {
  if (!ImGui::CollapsingHeader("Visibility per FP")) return;
  const Scene& scene = in.scene;
  const Registration& r = *scene.registration;
  const VisibilityModel* model = r.visibility;
  const Trace& t = r.trace;
  const auto& truth = scene.sample.truth;
  const bool known = truth && truth->fp_visibility;
  const bool can_flip = view.nav.move >= kMoveInitial;  // the baselines have no SPs to refit with
  ImGui::TextWrapped("An FP is judged occluded (vis unticked) where p(occluded) / p(visible) "
                     "exceeds its zeta. GT, the truth: V visible, S self-occluded, P under a patch; red "
                     "where it disagrees.");
  ImGui::TextWrapped(can_flip ? "Ticking flips a decision: a what-if (amber) that core refits."
                              : "Flipping decisions starts from the initial hypothesis or a move.");
  if (!begin_fitted_table("visibility", known ? 7 : 6,
                          ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit |
                              ImGuiTableFlags_NoPadOuterX)) {
    return;
  }
  for (const char* h : {"FP", "f1", "f2", "po/pv", "zeta", "vis"}) ImGui::TableSetupColumn(h);
  if (known) ImGui::TableSetupColumn("GT");
  ImGui::TableHeadersRow();
  for (int k = 0; k < kNumFPs; ++k) {
    const bool visible_truth = known && truth->fp_visibility->visible(k);
    const bool wrong = known && visible_truth != t.visible[k];
    ImGui::TableNextRow();
    if (wrong) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(std::string(fp_layout()[k].name).c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", t.f1[k]);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", t.f2[k]);
    ImGui::TableNextColumn();
    ImGui::Text("%.0e", t.occlusion_ratio[k]);
    ImGui::TableNextColumn();
    if (model) ImGui::Text("%.2g", model->zeta[k]);
    ImGui::TableNextColumn();
    bool use = view.nav.what_if ? view.nav.what_if->visible[k] : t.visible[k];
    const bool flipped = use != t.visible[k];
    ImGui::PushID(k);
    if (flipped) ImGui::PushStyleColor(ImGuiCol_CheckMark, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
    if (flipped) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.5f, 0.35f, 0.1f, 1.0f));
    if (!can_flip) ImGui::BeginDisabled();
    if (ImGui::Checkbox("##use", &use)) {
      if (!view.nav.what_if) view.nav.what_if = what_if_from(r, view.nav.move);
      view.nav.what_if->visible[k] = use;
    }
    if (!can_flip) ImGui::EndDisabled();
    if (flipped) ImGui::PopStyleColor(2);
    ImGui::PopID();
    if (known) {
      ImGui::TableNextColumn();
      const auto& v = *truth->fp_visibility;
      ImGui::TextUnformatted(v.externally_occluded[k] ? "P" : v.self_occluded[k] ? "S" : "V");
    }
    if (wrong) ImGui::PopStyleColor();
  }
  end_fitted_table();
}

// What the shown hypothesis is compared with, and both one's figures (compare.h).
void compare_section(const PanelInput& in, ViewState& view) {
  section("Compare");
  Comparison& c = view.compare;
  int with = static_cast<int>(c.with);
  ImGui::SetNextItemWidth(150);
  if (ImGui::Combo("with##compare", &with,
                   "nothing\0previous move\0FP(All)\0FP(Vis)\0initial\0best\0another policy\0"))
    c.with = static_cast<CompareWith>(with);
  if (c.with == CompareWith::OtherPolicy) {
    ImGui::SameLine();
    int policy = static_cast<int>(c.policy);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##comparepolicy", &policy, "network\0greedy\0random\0"))
      c.policy = static_cast<PolicyKind>(policy);
  }
  if (c.with == CompareWith::None || !in.hypothesis) return;
  if (!in.compared) {
    ImGui::TextDisabled("nothing to compare with here");
    return;
  }
  const Registration& r = *in.scene.registration;
  const HypothesisErrors shown = hypothesis_errors(*in.hypothesis, in.scene.sample, r);
  const HypothesisErrors other = hypothesis_errors(*in.compared, in.scene.sample, r);
  const auto line = [](const char* name, const HypothesisErrors& e, const ImVec4& colour) {
    std::string text = std::string(name) + ": s " + format_float("%.4f", e.s);
    if (e.nme) text += "  NME " + format_float("%.4f", *e.nme);
    if (e.nrme) text += "  NRME " + format_float("%.4f", *e.nrme);
    ImGui::TextColored(colour, "%s", text.c_str());
  };
  line("shown", shown, color(kMeshColor));
  line(in.compared_label.c_str(), other, color(kCompareColor));
  std::string delta = "shown - compared: s " + format_float("%+.4f", shown.s - other.s);
  if (shown.nme && other.nme) delta += "  NME " + format_float("%+.4f", *shown.nme - *other.nme);
  if (shown.nrme && other.nrme) delta += "  NRME " + format_float("%+.4f", *shown.nrme - *other.nrme);
  ImGui::TextWrapped("%s", delta.c_str());
}

void layers_section(const PanelInput& in, Layers& layers) {
  section("Layers");
  for (const LayerRow& row : layer_table()) {
    if (!row.label) continue;
    if (row.panel_x > 0) ImGui::SameLine(row.panel_x);
    ImGui::Checkbox(row.label, &(layers.*row.shown));
    if (!row.opacity) continue;
    ImGui::SameLine(120);
    ImGui::SliderFloat(("##" + std::string(row.session_key) + "_opacity").c_str(),
                       &(layers.*row.opacity), 0.0f, 1.0f, "opacity %.2f");
  }
  const Registration* r = in.scene.registration ? &*in.scene.registration : nullptr;
  if (layers.retrieval && r && r->trace.init.retrieved.empty()) {
    ImGui::TextDisabled("SPs by %s: nothing retrieved%s", r->trace.init.method.c_str(),
                        r->had_references ? "" : " (no --references)");
  }
  ImGui::SliderFloat("marker size", &layers.marker_size, 3.0f, 24.0f, "%.0f px");
  static const char* const kLayers[] = {"none",           "H_a: one FP",    "H_b: one NFP",
                                        "H_a: all (max)", "H_b: all (max)", "H_b sum"};
  int layer = static_cast<int>(layers.map);
  if (ImGui::Combo("map", &layer, kLayers, IM_ARRAYSIZE(kLayers)))
    layers.map = static_cast<MapLayer>(layer);
  if (layers.map == MapLayer::Fp || layers.map == MapLayer::Nfp) {
    const int count = layers.map == MapLayer::Fp ? kNumFPs : kNumNFPs;
    ImGui::SliderInt("landmark", &layers.map_index, 0, count - 1);
  }
  if (layers.map != MapLayer::None) {
    ImGui::Checkbox("blurred, as the score samples them (K)", &layers.map_blurred);
    ImGui::SliderFloat("map opacity", &layers.map_opacity, 0.0f, 1.0f, "%.2f");
    if (in.map.values.empty()) ImGui::TextDisabled("this sample has no such maps");
  }
}

void legend_section() {
  section("Legend");
  legend_marker(kFpColor, MarkerShape::Disc, "FP, visible");
  legend_marker(kFpColor, MarkerShape::Ring, "FP, self-occluded");
  legend_marker(kFpColor, MarkerShape::Square, "FP, occluded by an occluder");
  legend_marker(kNfpColor, MarkerShape::Disc, "NFP (same shapes)");
  legend_marker(kHypothesisFpColor, MarkerShape::Disc, "FP of the hypothesis");
  legend_marker(kHypothesisNfpColor, MarkerShape::Disc, "NFP of the hypothesis");
  legend_marker(kSpColor, MarkerShape::Disc, "SensiblePoint (and its path)");
  legend_marker(kSpColor, MarkerShape::Ring, "SensiblePoint's start");
  legend_marker(kMovingSpColor, MarkerShape::Disc, "the SP that moved (arrow: from where)");
  legend_marker(kDecisionRightColor, MarkerShape::Plus, "FP-net: judged visible, right (X)");
  legend_marker(kDecisionWrongColor, MarkerShape::Cross, "FP-net: judged occluded, wrong");
  ImGui::TextColored(color(kOccluderColor), "[ ]");
  ImGui::SameLine();
  ImGui::TextUnformatted("occluder");
  ImGui::TextColored(color(kMeshColor), "---");
  ImGui::SameLine();
  ImGui::TextUnformatted("the hypothesis's mesh (W: the true one)");
}

}  // namespace

void build_panels(const PanelInput& in, ViewState& view, int framebuffer_height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(
      ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(framebuffer_height)));
  ImGui::Begin("SHR Studio", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  // Every line of text wraps at the panel's edge rather than being cut there.
  ImGui::PushTextWrapPos(0.0f);
  if (!view.messages.status.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", view.messages.status.c_str());
    ImGui::PopStyleColor();
  }
  if (!view.messages.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", view.messages.error.c_str());
    ImGui::PopStyleColor();
  }
  sample_section(in, view);
  browse_section(in, view);
  if (SynthConfig* config = in.source.generator_config()) generator_section(*config, view);
  if (in.scene.registration) {
    registration_section(in, view);
    visibility_section(in, view);
    compare_section(in, view);
  }
  if (in.corrections && why_not_correctable(in.scene).empty())
    build_corrections_section(*in.corrections, in.scene, view);
  layers_section(in, view.layers);
  legend_section();
  section("Keys");
  ImGui::TextWrapped("F1 or ? lists every key.");
  ImGui::PopTextWrapPos();
  ImGui::End();
}

void build_map_legend(const MapView& map, const ViewState& view, int framebuffer_height) {
  if (view.layers.map == MapLayer::None || map.values.empty()) return;
  const float left = view.layers.panels ? static_cast<float>(kPanelWidth) + 8 : 8;
  const float bottom = static_cast<float>(framebuffer_height) - 8;
  ImGui::SetNextWindowPos(ImVec2(left, bottom), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSize(ImVec2(260, 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("##map_legend", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_AlwaysAutoResize);
  map_legend(map);
  ImGui::End();
}

void build_inspector(const HypothesisOverlay* hypothesis, ViewState& view) {
  if (!hypothesis || !hypothesis->valid || !view.nav.inspect) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 8, 8), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  // Wide enough for its title beside the close button: an auto-sized window cuts it otherwise.
  const char* title = "Landmark (tau of the shown hypothesis)";
  const ImGuiStyle& style = ImGui::GetStyle();
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(ImGui::CalcTextSize(title).x + 2 * style.WindowPadding.x + ImGui::GetFrameHeight() +
                 style.ItemInnerSpacing.x, 0),
      ImVec2(FLT_MAX, FLT_MAX));
  bool open = true;
  if (ImGui::Begin(title, &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                       ImGuiWindowFlags_NoSavedSettings)) {
    landmark_details(*hypothesis, *view.nav.inspect);
  }
  ImGui::End();
  if (!open) view.nav.inspect.reset();
}

void build_hover(const HypothesisOverlay* hypothesis, const ViewState& view) {
  if (!hypothesis || !view.nav.hover || !hypothesis->valid) return;
  ImGui::BeginTooltip();
  landmark_details(*hypothesis, *view.nav.hover);
  ImGui::EndTooltip();
}

namespace {

void optional_cell(const std::optional<float>& v, const char* format) {
  ImGui::TableNextColumn();
  if (v) {
    ImGui::Text(format, *v);
  } else {
    ImGui::TextDisabled("-");
  }
}

// Which rows the table lists and N / Shift+N visit: all, or those with one cause tag.
void cause_filter(const std::vector<ReviewRow>& rows, std::optional<FailureCause>& cause) {
  const auto label = [&](std::optional<FailureCause> c) {
    int n = 0;
    for (const ReviewRow& r : rows) n += !c || r.causes[static_cast<size_t>(*c)];
    return std::string(c ? failure_cause_name(*c) : "every row") + " (" + std::to_string(n) + ")";
  };
  ImGui::SetNextItemWidth(190);
  if (!ImGui::BeginCombo("##cause", label(cause).c_str())) return;
  if (ImGui::Selectable(label(std::nullopt).c_str(), !cause)) cause.reset();
  for (int c = 0; c < kFailureCauses; ++c) {
    const auto tag = static_cast<FailureCause>(c);
    if (ImGui::Selectable(label(tag).c_str(), cause == tag)) cause = tag;
  }
  ImGui::EndCombo();
}

// The cause tags' names, joined.
std::string cause_names(const FailureCauses& causes) {
  std::string names;
  for (int c = 0; c < kFailureCauses; ++c)
    if (causes[static_cast<size_t>(c)]) names += (names.empty() ? "" : ", ") + std::string(failure_cause_name(static_cast<FailureCause>(c)));
  return names;
}

// Failure navigation and the shown sample's flag and note.
void review_controls(DatasetReview& review, const std::vector<ReviewRow>& rows, ViewState& view,
                     PanelState& state) {
  if (!review.finished()) {
    const float done = static_cast<float>(review.registered()) / std::max(1, review.size());
    const std::string label = "registered " + std::to_string(review.registered()) + " / " +
                              std::to_string(review.size());
    ImGui::ProgressBar(done, ImVec2(-1, 0), label.c_str());
  }
  int metric = static_cast<int>(view.review.metric);
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("##metric", review_metric_name(view.review.metric))) {
    for (int m = 0; m < kReviewMetrics; ++m) {
      const auto chosen = static_cast<ReviewMetric>(m);
      if (ImGui::Selectable(review_metric_name(chosen), m == metric) && m != metric)
        view.review.metric = chosen, view.review.threshold = default_threshold(chosen);
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputFloat("##threshold", &view.review.threshold, 0, 0, "%.4g");
  ImGui::SameLine();
  cause_filter(rows, view.review.cause);
  int failures = 0;
  for (const ReviewRow& r : rows)
    failures += is_failure(r, view.review.metric, view.review.threshold, view.review.cause);
  ImGui::SameLine();
  ImGui::Text("%d failing", failures);
  ImGui::SameLine();
  if (ImGui::SmallButton("< prev (Shift+N)")) view.requests.review = Command::PreviousFailure;
  ImGui::SameLine();
  if (ImGui::SmallButton("next (N) >")) view.requests.review = Command::NextFailure;

  const int at = std::clamp(view.nav.sample_index, 0, static_cast<int>(rows.size()) - 1);
  const ReviewRow& row = rows[static_cast<size_t>(at)];
  bool flagged = row.flagged;
  if (ImGui::Checkbox(("flag " + row.id + " (F)").c_str(), &flagged))
    view.requests.review = Command::ToggleFlag;
  ImGui::SameLine();
  if (state.note_for != at && !ImGui::IsAnyItemActive()) state.note = row.note, state.note_for = at;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##note", "note on this sample", &state.note);
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    try {
      review.set_note(at, state.note);
    } catch (const std::exception& e) {
      view.messages.error = e.what();
    }
  }
}

void review_table(const std::vector<ReviewRow>& rows, ViewState& view, PanelState& state) {
  constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                     ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX |
                                     ImGuiTableFlags_BordersInnerV |
                                     ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Resizable;
  struct Column {
    const char* name;
    ReviewColumn column;
    const char* format;  // of column_value; null: drawn apart
    const char* tooltip;
    float width = 0;  // 0: fitted to the header (the rows fill in later)
  };
  static const Column kColumns[] = {
      {"#", ReviewColumn::Index, nullptr, "the sample's number"},
      {"id", ReviewColumn::Id, nullptr, "the entry's name"},
      {"s SHR", ReviewColumn::ScoreBest, "%.4f", "the best hypothesis's alignment score"},
      {"NRME SHR", ReviewColumn::NrmeBest, "%.4f", "the best hypothesis's NRME (a true pose)"},
      {"NRME FP(Vis)", ReviewColumn::NrmeFpVis, "%.4f", "FP(Vis)'s NRME (a true pose)"},
      {"vis err", ReviewColumn::VisibilityErrors, "%.0f", "FP visibility decisions the truth disagrees with"},
      {"NME FP", ReviewColumn::NmeFpNet, "%.4f", "FP-net's detections: mean FP error over omega (Table 2)"},
      {"NME SHR", ReviewColumn::NmeShr, "%.4f", "FP-net+SHR's landmarks: mean FP error over omega (Table 2)"},
      {"NME dlib", ReviewColumn::NmeDlib, "%.4f", "dlib's 68-point predictor (shr-studio --dlib)"},
      {"fails", ReviewColumn::Failures, nullptr, "the methods whose NME is above 0.04 (Table 2's failure)", 110},
      {"occl", ReviewColumn::Occluded, "%.2f", "the share of the 19 FPs the truth says are hidden"},
      {"yaw", ReviewColumn::Yaw, "%.0f", "degrees; the true pose's (T) or the best hypothesis's"},
      {"pitch", ReviewColumn::Pitch, "%.0f", "degrees"},
      {"roll", ReviewColumn::Roll, "%.0f", "degrees"},
      {"dNME", ReviewColumn::DeltaNme, "%+.4f", "SHR minus FP(Vis): projected FPs' NME (> 0: SHR made it worse)"},
      {"dNRME", ReviewColumn::DeltaNrme, "%+.4f", "SHR minus FP(Vis): NRME (a true pose)"},
      {"ds", ReviewColumn::DeltaS, "%+.4f", "SHR minus FP(Vis): alignment score"},
      {"causes", ReviewColumn::Causes, nullptr, "core's cause tags (failure_causes.h)", 300},
      {"flag", ReviewColumn::Flag, nullptr, "flagged by an annotator (F)"},
  };
  constexpr int kCount = static_cast<int>(sizeof kColumns / sizeof kColumns[0]);
  if (!ImGui::BeginTable("review", kCount + 1, kFlags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(2, 1);
  for (const Column& c : kColumns) {
    ImGui::TableSetupColumn(c.name, c.column == ReviewColumn::Index ? ImGuiTableColumnFlags_DefaultSort : 0,
                            c.width, static_cast<ImGuiID>(c.column));
  }
  // Fixed, not stretched: the table scrolls sideways.
  ImGui::TableSetupColumn("note / problem", ImGuiTableColumnFlags_NoSort | ImGuiTableColumnFlags_WidthFixed,
                          360, static_cast<ImGuiID>(ReviewColumn::Id));
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (int c = 0; c <= kCount; ++c) {  // TableHeadersRow's, with each column's tooltip
    if (!ImGui::TableSetColumnIndex(c)) continue;
    ImGui::PushID(c);
    ImGui::TableHeader(ImGui::TableGetColumnName(c));
    ImGui::PopID();
    if (c < kCount && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kColumns[c].tooltip);
  }
  ReviewColumn by = ReviewColumn::Index;
  bool ascending = true;
  if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount > 0) {
    by = static_cast<ReviewColumn>(specs->Specs[0].ColumnUserID);
    ascending = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
  }
  const std::vector<int> order = sorted_rows(rows, by, ascending, view.review.cause);
  // Bring the shown sample's row into view when the sample changes (N, Shift+N, the panel).
  if (state.scrolled_to != view.nav.sample_index) {
    state.scrolled_to = view.nav.sample_index;
    const auto at = std::find(order.begin(), order.end(), view.nav.sample_index);
    const float row = ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().CellPadding.y;
    const float y = row * static_cast<float>(at - order.begin());
    if (y < ImGui::GetScrollY() || y > ImGui::GetScrollY() + ImGui::GetWindowHeight() - 2 * row)
      ImGui::SetScrollY(std::max(0.0f, y - 0.5f * ImGui::GetWindowHeight()));
  }
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(order.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const ReviewRow& r = rows[static_cast<size_t>(order[static_cast<size_t>(i)])];
      const bool failing = is_failure(r, view.review.metric, view.review.threshold, view.review.cause);
      ImGui::TableNextRow();
      if (failing) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.5f, 0.45f, 1.0f));
      ImGui::TableNextColumn();
      if (ImGui::Selectable(std::to_string(r.index + 1).c_str(), r.index == view.nav.sample_index,
                            ImGuiSelectableFlags_SpanAllColumns)) {
        view.nav.sample_index = r.index;
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.id.c_str());
      for (int c = 2; c < kCount; ++c) {
        const Column& column = kColumns[c];
        if (column.format) {
          optional_cell(column_value(r, column.column), column.format);
          if (column.column == ReviewColumn::Yaw && r.pose_from_truth) {
            ImGui::SameLine(0, 2);
            ImGui::TextDisabled("T");
          }
          continue;
        }
        ImGui::TableNextColumn();
        std::string text;
        if (column.column == ReviewColumn::Failures) {
          for (const std::string& m : landmark_failures(r)) text += (text.empty() ? "" : " ") + m;
        } else if (column.column == ReviewColumn::Causes) {
          text = cause_names(r.causes);
        } else {
          text = r.flagged ? "F" : "";
        }
        ImGui::TextUnformatted(text.c_str());
      }
      ImGui::TableNextColumn();
      if (!r.done) {
        ImGui::TextDisabled("registering...");
      } else {
        ImGui::TextUnformatted(r.problem.empty() ? r.note.c_str() : r.problem.c_str());
      }
      if (failing) ImGui::PopStyleColor();
    }
  }
  ImGui::EndTable();
}

}  // namespace

void build_review(DatasetReview* review, ViewState& view, PanelState& state, int fb_w,
                  int fb_h) {
  if (!view.review.table) return;
  const float left = view.layers.panels ? static_cast<float>(kPanelWidth) + 8 : 8;
  const float width = std::max(320.0f, static_cast<float>(fb_w) - left - 8);
  const float height = std::min(300.0f, 0.45f * static_cast<float>(fb_h));
  ImGui::SetNextWindowPos(ImVec2(left, static_cast<float>(fb_h) - height - 8), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.92f);
  const std::string title =
      review ? std::string("Dataset (F2 closes), ") + policy_kind_name(review->policy()) +
                   " policy: flags and notes in " + review->csv_path()
             : std::string("Dataset (F2 closes)");
  if (ImGui::Begin((title + "###review").c_str(), &view.review.table,
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    if (!review) {
      ImGui::TextWrapped("The table reviews a dataset folder: open one (shr-studio DATASET).");
    } else {
      const std::vector<ReviewRow> rows = review->rows();
      if (!rows.empty()) {
        review_controls(*review, rows, view, state);
        review_table(rows, view, state);
      }
    }
  }
  ImGui::End();
}

void build_drawing_box(const ViewState& view, const cv::Size& image, int fb_w, int fb_h) {
  if (!view.nav.drawing_box || image.empty()) return;
  const cv::Rect2f& b = *view.nav.drawing_box;
  const Eigen::Matrix3f to_fb = image_to_framebuffer(image, view, fb_w, fb_h);
  // Framebuffer pixels to ImGui's (they differ on high-DPI displays).
  const float scale = std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1e-3f);
  const auto screen = [&](float x, float y) {
    const Eigen::Vector3f p = to_fb * Eigen::Vector3f(x, y, 1.0f);
    return ImVec2(p.x() / scale, p.y() / scale);
  };
  ImGui::GetForegroundDrawList()->AddRect(screen(b.x, b.y), screen(b.br().x, b.br().y),
                                          ImGui::GetColorU32(color(kFaceBoxColor)), 0.0f, 0, 2.0f);
}

void build_help(ViewState& view) {
  if (!view.layers.help) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (ImGui::Begin("Keys (F1 closes)", &view.layers.help,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (const KeyHelp& k : key_help()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "%s", k.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(k.what.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace shr::ui
