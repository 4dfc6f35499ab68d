#include "shr/ui/panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdio>
#include <vector>

#include "shr/ui/colormap.h"
#include "shr/ui/commands.h"
#include "shr/ui/layers.h"
#include "shr/ui/overlay_renderer.h"
#include "shr/ui/review.h"

namespace shr::ui {

namespace {

ImVec4 color(const std::array<float, 3>& rgb) { return {rgb[0], rgb[1], rgb[2], 1.0f}; }

// A titled section (ImGui 1.86 has no SeparatorText).
void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "%s", title);
  ImGui::Separator();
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
  if (!s.truth) return;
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
  if (in.scene.mesh) {
    ImGui::TextWrapped("mesh: %s, %d vertices", in.scene.mesh->model_name.c_str(),
                       in.scene.mesh->vertex_count);
  } else if (!in.scene.note.empty()) {
    ImGui::TextWrapped("%s", in.scene.note.c_str());
  }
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

// A plot of one value per move with the shown move marked; clicking it shows that move.
// The timeline is grouped as the protocol runs: a faint line where each SP's run starts, a
// brighter one where each iteration does.
void move_plot(const char* id, const char* label, const std::vector<float>& values, float height,
               int run_length, int iteration_length, ViewState& view) {
  const int n = static_cast<int>(values.size());
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, height);
  ImGui::PlotLines(id, values.data(), n, 0, label, FLT_MAX, FLT_MAX, size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int m = run_length; m < n && run_length > 0; m += run_length) {
    const float x = at.x + size.x * static_cast<float>(m) / static_cast<float>(std::max(1, n - 1));
    const bool iteration = iteration_length > 0 && m % iteration_length == 0;
    draw->AddLine({x, at.y}, {x, at.y + size.y},
                  iteration ? IM_COL32(255, 255, 255, 110) : IM_COL32(255, 255, 255, 40));
  }
  if (ImGui::IsItemClicked() && n > 1) {
    const float f = (ImGui::GetIO().MousePos.x - at.x) / size.x;
    view.nav.move = std::clamp(static_cast<int>(std::lround(f * (n - 1))), 0, n - 1);
  }
  if (view.nav.move >= 0 && n > 1) {
    const float x = at.x + size.x * static_cast<float>(view.nav.move) / static_cast<float>(n - 1);
    ImGui::GetWindowDrawList()->AddLine({x, at.y}, {x, at.y + size.y}, IM_COL32(80, 160, 255, 255));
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
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("moves / s", &view.playback.speed, 1.0f, 240.0f, "%.0f",
                     ImGuiSliderFlags_Logarithmic);
  // s (and NRME, with ground truth) over the moves, the current one marked; a click jumps.
  std::vector<float> s(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) s[static_cast<size_t>(i)] = t.moves[static_cast<size_t>(i)].score.s;
  const int run = n > 0 ? t.moves.back().step : 0;
  const int iteration = run * static_cast<int>(t.sp_fps.size());
  move_plot("##s", "s", s, 50, run, iteration, view);
  const std::vector<float>& nrme = r.figures.move_nrme;
  if (!nrme.empty()) move_plot("##nrme", "NRME", nrme, 36, run, iteration, view);
  if (view.nav.what_if && in.hypothesis) what_if_lines(in, view);
  if (view.nav.move < 0) {
    const ScoredPose& ref = reference_hypothesis(t, view.nav.move);
    const std::optional<float>& e = reference_figures(r.figures, view.nav.move).nrme;
    if (!ref.valid) {
      ImGui::Text("%s: too few points to fit a pose (the initial hypothesis is shown)",
                  reference_name(view.nav.move));
    } else if (e) {
      ImGui::Text("%s: s %.4f  NRME %.4f", reference_name(view.nav.move), ref.score.s, *e);
    } else {
      ImGui::Text("%s: s %.4f", reference_name(view.nav.move), ref.score.s);
    }
    if (ref.fallback) ImGui::TextDisabled("FP(All)'s pose: fewer than 4 FPs judged visible");
    return;
  }
  const Move& m = t.moves[static_cast<size_t>(view.nav.move)];
  ImGui::Text("iteration %d, SP %d (FP %d), step %d: %s", m.iteration + 1, m.sp + 1,
              t.sp_fps[static_cast<size_t>(m.sp)], m.step, action_name(m.action));
  ImGui::Text("p(up down left right) %.2f %.2f %.2f %.2f", m.probabilities[0], m.probabilities[1],
              m.probabilities[2], m.probabilities[3]);
  ImGui::Text("s %.4f (%.3f %.3f %.3f) reward %+.4f", m.score.s, m.score.s1, m.score.s2, m.score.s3,
              m.reward);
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
  if (!ImGui::BeginTable("visibility", known ? 7 : 6,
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
  ImGui::EndTable();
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
  ImGui::TextColored(color(kOccluderColor), "[ ]");
  ImGui::SameLine();
  ImGui::TextUnformatted("occluder");
  ImGui::TextColored(color(kMeshColor), "---");
  ImGui::SameLine();
  ImGui::TextUnformatted("mesh at the hypothesis (else true) pose");
}

}  // namespace

void build_panels(const PanelInput& in, ViewState& view, int framebuffer_height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(
      ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(framebuffer_height)));
  ImGui::Begin("SHR Studio", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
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
  }
  if (in.corrections && why_not_correctable(in.scene).empty())
    build_corrections_section(*in.corrections, in.scene, view);
  layers_section(in, view.layers);
  legend_section();
  section("Keys");
  ImGui::TextWrapped("F1 or ? lists every key.");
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
  bool open = true;
  if (ImGui::Begin("Landmark (tau of the shown hypothesis)", &open,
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
  ImGui::SetNextItemWidth(190);
  if (ImGui::BeginCombo("##metric", review_metric_name(view.review.metric))) {
    for (int m = 0; m < kReviewMetrics; ++m) {
      if (ImGui::Selectable(review_metric_name(static_cast<ReviewMetric>(m)), m == metric))
        view.review.metric = static_cast<ReviewMetric>(m);
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputFloat("##threshold", &view.review.threshold, 0, 0, "%.4g");
  int failures = 0;
  for (const ReviewRow& r : rows)
    failures += is_failure(r, view.review.metric, view.review.threshold);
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
                                     ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV |
                                     ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Resizable;
  if (!ImGui::BeginTable("review", 8, kFlags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  const auto column = [](const char* name, ReviewColumn c, ImGuiTableColumnFlags flags = 0) {
    ImGui::TableSetupColumn(name, flags, 0, static_cast<ImGuiID>(c));
  };
  column("#", ReviewColumn::Index, ImGuiTableColumnFlags_DefaultSort);
  column("id", ReviewColumn::Id);
  column("s SHR", ReviewColumn::ScoreBest);
  column("NRME SHR", ReviewColumn::NrmeBest);
  column("NRME FP(Vis)", ReviewColumn::NrmeFpVis);
  column("vis err", ReviewColumn::VisibilityErrors);
  column("flag", ReviewColumn::Flag);
  column("note / problem", ReviewColumn::Id, ImGuiTableColumnFlags_NoSort | ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableHeadersRow();
  ReviewColumn by = ReviewColumn::Index;
  bool ascending = true;
  if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount > 0) {
    by = static_cast<ReviewColumn>(specs->Specs[0].ColumnUserID);
    ascending = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
  }
  const std::vector<int> order = sorted_rows(rows, by, ascending);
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
      const bool failing = is_failure(r, view.review.metric, view.review.threshold);
      ImGui::TableNextRow();
      if (failing) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.5f, 0.45f, 1.0f));
      ImGui::TableNextColumn();
      if (ImGui::Selectable(std::to_string(r.index + 1).c_str(), r.index == view.nav.sample_index,
                            ImGuiSelectableFlags_SpanAllColumns)) {
        view.nav.sample_index = r.index;
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.id.c_str());
      optional_cell(r.s_best, "%.4f");
      optional_cell(r.nrme_best, "%.4f");
      optional_cell(r.nrme_fp_vis, "%.4f");
      optional_cell(metric_value(r, ReviewMetric::VisibilityErrors), "%.0f");
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.flagged ? "F" : "");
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
