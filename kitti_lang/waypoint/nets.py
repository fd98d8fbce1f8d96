"""The three networks (torch). Shapes: ``B`` BEVs, ``T`` tokens per BEV, ``C`` input channels.

- :class:`CnnD` (WGN CNN-Dense, paper Fig. 4, Sec. III-D): a residual CNN encodes the BEV to a feature
  vector; per token, the feature is concatenated with the token's embedding and passed through
  ``dense_layers`` dense layers of ``dense_width`` to ``z_mu`` and ``z_sigma``: ``mu = z_mu`` (eq. 3,
  in units of ``waypoint_scale_m``) and ``sigma = ELU(z_sigma) + 1`` (eq. 4 shifted by one so that sigma > 0,
  as in mixture density networks).
- :class:`EncoderDecoder` (paper Fig. 3, Sec. III-C; Baselines 1 and 2): the same kind of residual encoder,
  a decoder of upsampling conv stages with skip connections (U-Net style), and a 2-channel sigmoid goal map
  ``[goal, background]`` at the stem's resolution (1 m cells by default). No token input.
- Both carry a :class:`SceneHead` on the encoder feature: logits of junction ahead, left / straight / right
  offered, traffic light, and the junction's ego-x distance (in units of ``waypoint_scale_m``).

The input is average-pooled by ``downsample`` first (0.25 m -> 0.5 m by default), which keeps thin classes
(lane markings, poles, signal heads) as fractional activations, then a 5x5 stem of stride ``stem_stride``:
cheap enough for a few milliseconds per BEV on one CPU core.
"""

from __future__ import annotations

import torch
from torch import nn
from torch.nn import functional as F

from kitti_lang.waypoint.settings import ModelSettings

N_TOKENS = 8
SCENE_LOGITS = ("junction", "left", "straight", "right", "traffic_light")


def input_channels(settings: ModelSettings) -> int:
    return (9 if settings.input == "semantic" else 2) + (2 if settings.coords else 0)


def _strides(settings: ModelSettings) -> tuple[int, ...]:
    return tuple(settings.strides) if settings.strides is not None else (2,) * (len(settings.channels) - 1)


class ResBlock(nn.Module):
    """Two 3x3 convs with batch norm; stride 2 and a 1x1 projection on the shortcut when the shape changes."""

    def __init__(self, c_in: int, c_out: int, stride: int = 1):
        super().__init__()
        self.conv1 = nn.Conv2d(c_in, c_out, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(c_out)
        self.conv2 = nn.Conv2d(c_out, c_out, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(c_out)
        self.short = None
        if stride != 1 or c_in != c_out:
            self.short = nn.Sequential(nn.Conv2d(c_in, c_out, 1, stride, bias=False), nn.BatchNorm2d(c_out))

    def forward(self, x):
        y = F.relu(self.bn1(self.conv1(x)))
        y = self.bn2(self.conv2(y))
        return F.relu(y + (x if self.short is None else self.short(x)))


class Encoder(nn.Module):
    """pool -> [coordinate channels] -> 5x5 stem -> strided residual stages. Returns the stage outputs
    (finest first)."""

    def __init__(self, c_in: int, channels: tuple[int, ...], downsample: int, stem_stride: int,
                 strides: tuple[int, ...] | None = None, coords: bool = False):
        super().__init__()
        self.pool = nn.AvgPool2d(downsample) if downsample > 1 else nn.Identity()
        self.coords = coords
        self.stem = nn.Sequential(nn.Conv2d(c_in, channels[0], 5, stem_stride, 2, bias=False),
                                  nn.BatchNorm2d(channels[0]), nn.ReLU())
        strides = strides or (2,) * (len(channels) - 1)
        self.stages = nn.ModuleList(ResBlock(a, b, s) for a, b, s in zip(channels[:-1], channels[1:], strides))

    def forward(self, x, pooled: bool = False):
        """x: (B, C, H, W) one-hot, or with ``pooled`` already average-pooled by ``downsample``
        (:func:`kitti_lang.waypoint.inputs.pooled`, numerically the same)."""
        x = x if pooled else self.pool(x)
        if self.coords:
            x = with_coords(x)
        x = self.stem(x)
        outs = [x]
        for s in self.stages:
            x = s(x)
            outs.append(x)
        return outs


def with_coords(x: torch.Tensor) -> torch.Tensor:
    """``x`` (B, C, H, W) with two coordinate channels appended: row and column, each from -1 to 1."""
    B, _, h, w = x.shape
    r = torch.linspace(-1.0, 1.0, h, dtype=x.dtype).view(1, 1, h, 1).expand(B, 1, h, w)
    c = torch.linspace(-1.0, 1.0, w, dtype=x.dtype).view(1, 1, 1, w).expand(B, 1, h, w)
    return torch.cat([x, r, c], 1)


class SceneHead(nn.Module):
    def __init__(self, feature_dim: int):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(feature_dim, 128), nn.ReLU(), nn.Linear(128, len(SCENE_LOGITS) + 1))

    def forward(self, f) -> torch.Tensor:
        """(B, 6): 5 logits (SCENE_LOGITS) and the junction distance."""
        return self.net(f)


def _flat_dim(settings: ModelSettings, shape: tuple[int, int]) -> int:
    h, w = shape[0] // settings.downsample, shape[1] // settings.downsample
    h, w = (h - 1) // settings.stem_stride + 1, (w - 1) // settings.stem_stride + 1
    for s in _strides(settings):
        h, w = (h - 1) // s + 1, (w - 1) // s + 1
    return settings.channels[-1] * h * w


class CnnD(nn.Module):
    def __init__(self, settings: ModelSettings, shape: tuple[int, int] = (128, 128)):
        super().__init__()
        self.settings = settings
        self.encoder = Encoder(input_channels(settings), settings.channels, settings.downsample, settings.stem_stride,
                               _strides(settings), settings.coords)
        self.feature = nn.Sequential(nn.Flatten(), nn.Linear(_flat_dim(settings, shape), settings.feature_dim), nn.ReLU())
        self.token = nn.Embedding(N_TOKENS, settings.token_dim)
        layers, d = [], settings.feature_dim + settings.token_dim
        for _ in range(settings.dense_layers):
            layers += [nn.Linear(d, settings.dense_width), nn.ReLU()]
            if settings.dropout > 0:
                layers.append(nn.Dropout(settings.dropout))
            d = settings.dense_width
        self.dense = nn.Sequential(*layers)
        self.out = nn.Linear(d, 2 + (1 if settings.isotropic_sigma else 2))
        self.scene = SceneHead(settings.feature_dim)

    def encode(self, x, pooled: bool = False):
        """(B, C, H, W) -> (B, feature_dim)."""
        return self.feature(self.encoder(x, pooled)[-1])

    def head(self, f, tokens):
        """f (B, F), tokens (B, T) long -> mu (B, T, 2) in scale units, sigma (B, T, 2)."""
        B, T = tokens.shape
        z = torch.cat([f[:, None].expand(B, T, f.shape[-1]), self.token(tokens)], -1)
        o = self.out(self.dense(z))
        mu, zs = o[..., :2], o[..., 2:]
        sigma = F.elu(zs) + 1.0 + 1e-3
        if sigma.shape[-1] == 1:
            sigma = sigma.expand(B, T, 2)
        return mu, sigma

    def forward(self, x, tokens, pooled: bool = False):
        f = self.encode(x, pooled)
        mu, sigma = self.head(f, tokens)
        return mu, sigma, self.scene(f)


class EncoderDecoder(nn.Module):
    def __init__(self, settings: ModelSettings, shape: tuple[int, int] = (128, 128)):
        super().__init__()
        self.settings = settings
        ch = settings.channels
        self.encoder = Encoder(input_channels(settings), ch, settings.downsample, settings.stem_stride, _strides(settings),
                               settings.coords)
        self.feature = nn.Sequential(nn.Flatten(), nn.Linear(_flat_dim(settings, shape), settings.feature_dim), nn.ReLU())
        self.scene = SceneHead(settings.feature_dim)
        self.ups = nn.ModuleList()
        dec = list(ch[::-1][1:-1]) + [max(8, ch[0] * 2 // 3)]
        deep = ch[-1]
        for skip, out in zip(ch[::-1][1:], dec):
            self.ups.append(nn.Sequential(nn.Conv2d(deep + skip, out, 3, 1, 1, bias=False), nn.BatchNorm2d(out), nn.ReLU()))
            deep = out
        self.logits = nn.Conv2d(deep, 2, 1)

    def forward(self, x, pooled: bool = False):
        """-> goal-map logits (B, 2, h, w) ([goal, background]) and scene output (B, 6)."""
        outs = self.encoder(x, pooled)
        scene = self.scene(self.feature(outs[-1]))
        y = outs[-1]
        for up, skip in zip(self.ups, outs[::-1][1:]):
            y = F.interpolate(y, size=skip.shape[-2:], mode="nearest")
            y = up(torch.cat([y, skip], 1))
        return self.logits(y), scene


def build(settings: ModelSettings, shape: tuple[int, int] = (128, 128)) -> nn.Module:
    return CnnD(settings, shape) if settings.architecture == "cnn-d" else EncoderDecoder(settings, shape)


# ---- inference without nn.Module dispatch ------------------------------------------------------------------
# The replay runs one BEV at a time, where the per-module call overhead of nn.Module (hooks, __getattr__) is
# ~10 % of CnnD's encoder. These functions run the same aten operations with the same arguments as the
# modules' forward in eval mode (Conv2d -> F.conv2d, BatchNorm2d -> F.batch_norm with the running statistics,
# ReLU -> F.relu, Linear -> F.linear, Dropout -> identity, ...), so the numbers are the same bit for bit
# (tests/test_waypoint_nets.py compares them for every preset). ``eval_ready(net)`` says when they apply: a
# network in eval mode, built from these classes, with no hooks anywhere.

_LEAVES = (nn.Conv2d, nn.BatchNorm2d, nn.ReLU, nn.Linear, nn.Flatten, nn.Dropout, nn.Identity, nn.Sequential,
           nn.AvgPool2d, nn.Embedding, nn.ModuleList, ResBlock, Encoder, SceneHead, CnnD, EncoderDecoder)


def eval_ready(net: nn.Module) -> bool:
    """Whether :func:`encode_eval` / :func:`head_eval` / :func:`scene_eval` / :func:`ed_eval` give ``net``'s own
    numbers: eval mode, only the module kinds above, zero-padded convolutions, batch norms with running
    statistics, no forward hooks or pre-hooks (global or on any module)."""
    from torch.nn.modules import module as mod

    if getattr(mod, "_global_forward_hooks", None) or getattr(mod, "_global_forward_pre_hooks", None) \
            or getattr(mod, "_global_forward_hooks_always_called", None):
        return False
    for m in net.modules():
        if m.training or type(m) not in _LEAVES or m._forward_hooks or m._forward_pre_hooks:
            return False
        if isinstance(m, nn.Conv2d) and m.padding_mode != "zeros":
            return False
        if isinstance(m, nn.BatchNorm2d) and (m.running_mean is None or m.running_var is None):
            return False
        if isinstance(m, nn.Embedding) and m.max_norm is not None:
            return False
    return True


def _compiled(m: nn.Module):
    """The module's eval-mode forward as one function of the same aten call, with the module's tensors and
    settings bound (no attribute lookups per call); a Sequential becomes the chain of its parts. The tensors are bound by reference: weights loaded in
    place later are seen, replaced Parameter objects are not (see :func:`compile_eval`)."""
    if isinstance(m, nn.Conv2d):
        w, b, st, pad, dil, g = m.weight, m.bias, m.stride, m.padding, m.dilation, m.groups
        return lambda x: F.conv2d(x, w, b, st, pad, dil, g)
    if isinstance(m, nn.BatchNorm2d):
        rm, rv, w, b, mom, eps = m.running_mean, m.running_var, m.weight, m.bias, \
            (0.0 if m.momentum is None else m.momentum), m.eps
        return lambda x: F.batch_norm(x, rm, rv, w, b, False, mom, eps)
    if isinstance(m, nn.ReLU):
        ip = m.inplace
        return lambda x: F.relu(x, inplace=ip)
    if isinstance(m, nn.Linear):
        w, b = m.weight, m.bias
        return lambda x: F.linear(x, w, b)
    if isinstance(m, nn.Flatten):
        a, e = m.start_dim, m.end_dim
        return lambda x: x.flatten(a, e)
    if isinstance(m, (nn.Dropout, nn.Identity)):
        return lambda x: x
    if isinstance(m, nn.Sequential):
        fns = tuple(_compiled(sub) for sub in m if not isinstance(sub, (nn.Dropout, nn.Identity)))

        def chain(x):
            for f in fns:
                x = f(x)
            return x
        return chain
    raise TypeError(f"no functional form for {type(m).__name__}")


class EvalForward:
    """:func:`encode_eval`, :func:`head_eval`, :func:`scene_eval` and :func:`ed_eval` of one network with its
    modules compiled once (:func:`_compiled`): the same operations, without per-call attribute lookups. Build it
    after the weights are loaded (``compile_eval(net)``); it reads the network's parameter tensors, so it stays
    right when they are changed in place, not when they are replaced."""

    def __init__(self, net: nn.Module):
        self.net = net
        e = net.encoder
        self._stem = _compiled(e.stem)
        self._stages = tuple((_compiled(s.conv1), _compiled(s.bn1), _compiled(s.conv2), _compiled(s.bn2),
                              None if s.short is None else _compiled(s.short)) for s in e.stages)
        self._coords = e.coords
        self._feature = _compiled(net.feature)
        self._scene = _compiled(net.scene.net)
        if isinstance(net, CnnD):
            self._dense, self._out = _compiled(net.dense), _compiled(net.out)
        else:
            self._ups = tuple(_compiled(up) for up in net.ups)
            self._logits = _compiled(net.logits)

    def _outs(self, x):
        if self._coords:
            x = with_coords(x)
        x = self._stem(x)
        outs = [x]
        for conv1, bn1, conv2, bn2, short in self._stages:
            y = bn2(conv2(F.relu(bn1(conv1(x)))))
            x = F.relu(y + (x if short is None else short(x)))
            outs.append(x)
        return outs

    def encode(self, x):
        return self._feature(self._outs(x)[-1])

    def head(self, f, tokens):
        B, T = tokens.shape
        emb = self.net.token
        z = torch.cat([f[:, None].expand(B, T, f.shape[-1]),
                       F.embedding(tokens, emb.weight, emb.padding_idx, emb.max_norm, emb.norm_type,
                                   emb.scale_grad_by_freq, emb.sparse)], -1)
        o = self._out(self._dense(z))
        mu, zs = o[..., :2], o[..., 2:]
        sigma = F.elu(zs) + 1.0 + 1e-3
        if sigma.shape[-1] == 1:
            sigma = sigma.expand(B, T, 2)
        return mu, sigma

    def scene(self, f):
        return self._scene(f)

    def ed(self, x):
        outs = self._outs(x)
        scene = self._scene(self._feature(outs[-1]))
        y = outs[-1]
        for up, skip in zip(self._ups, outs[::-1][1:]):
            y = F.interpolate(y, size=skip.shape[-2:], mode="nearest")
            y = up(torch.cat([y, skip], 1))
        return self._logits(y), scene


def compile_eval(net: nn.Module) -> EvalForward | None:
    """The :class:`EvalForward` of ``net`` when :func:`eval_ready`, else None."""
    return EvalForward(net) if eval_ready(net) else None


def encode_eval(net: CnnD, x):
    """``net.encode(x, pooled=True)`` (:class:`EvalForward`, built for this call)."""
    return EvalForward(net).encode(x)


def head_eval(net: CnnD, f, tokens):
    """``net.head(f, tokens)``."""
    return EvalForward(net).head(f, tokens)


def scene_eval(net, f):
    """``net.scene(f)``."""
    return EvalForward(net).scene(f)


def ed_eval(net: EncoderDecoder, x):
    """``net(x, pooled=True)``: goal-map logits and scene output."""
    return EvalForward(net).ed(x)
