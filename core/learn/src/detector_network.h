// The heatmap networks SHR Studio trains (private to shr_learn): FP-net and NFP-net as
// TorchScript modules written in TorchScript's own language, so that the module trained here
// is the module exported, and any TorchScript runtime (torch.jit.load, TorchScriptDetector)
// runs it without this code.
//
// Both take a [B, 3, 160, 160] normalised RGB view (face_view.h) and give [B, K, 80, 80]
// maps: 80x80 is the paper's map size, half the input keeps each map pixel on two input
// pixels. Sizes were chosen for this project's machines (2 CPU cores, no GPU): ~0.2 GMAC
// per face each, so that both run in about 50 ms and train in minutes per epoch.
//
// - FP-net (19 maps, H_a): a fully convolutional encoder (80 -> 40 -> 20 -> 10, 16 to 128
//   channels, two 3x3 convolutions per scale) and a decoder of stride-2 deconvolutions back
//   to 80, each added to the encoder's map of the same scale (their fine detail localises the
//   peaks). The paper asks for deconvolution layers so that intermediate layers serve shape
//   retrieval: `features` gives four candidates (encoder 20x20, bottleneck 10x10, decoder
//   20x20 and 40x40, each average-pooled to 4x4), the layer kept is chosen by LDA.
// - NFP-net (21 maps, H_b): a separate one-level hourglass (Newell et al.): residual blocks,
//   max-pooling down to 10x10, nearest upsampling, and a residual skip branch at each scale.
//
// Every convolution is followed by batch normalisation and ReLU except the 1x1 head, which
// regresses Gaussian heatmaps; `forward` clamps the maps to [0, 1], the engine's confidences.
#pragma once

#include <torch/script.h>

#include <cstdint>
#include <string>

namespace shr::detail {

inline constexpr int kNetworkInput = 160;
inline constexpr int kFeatureLayers = 4;

// A new network with Kaiming-initialised weights from `seed`. `width` is the channel count
// at the 80x80 scale (doubling at each coarser scale, 128 at most by default: width 16).
// Methods: forward(x) -> maps in [0, 1] (FP-net: a tuple (maps, feature of the chosen
// layer)); raw(x) -> the unclamped maps, for training; FP-net also features(x) -> the
// candidate layers, and the attribute `feature_layer`.
torch::jit::Module make_fp_net(int width, uint64_t seed);
torch::jit::Module make_nfp_net(int width, uint64_t seed);

}  // namespace shr::detail
