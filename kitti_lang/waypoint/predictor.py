"""Run a trained waypoint network on BEVs: the replay's entry point.

    from kitti_lang.waypoint import WaypointPredictor
    wgn = WaypointPredictor.load("cnn-d")          # shipped checkpoint; or .load(path=...)
    bev = db.bev(x, y, yaw, wgn.spec)              # ed-nosem wants db.occupancy(...): see wgn.input_kind
    p = wgn.predict(bev, "L")                      # Prediction(waypoint_ego, sigma, scene, ...)

CNN-D's waypoint is the Gaussian's mean moved onto the road the BEV shows when it falls a little off it
(:mod:`kitti_lang.waypoint.snap`; ``WaypointPredictor.snap``, on by default for CNN-D; ``Prediction.mean_ego``
keeps the network's own mean). ``Prediction.scene`` (:class:`SceneInfo`) is what the token pointer needs, read from the BEV by the
network's scene head (never from the road graph): junction ahead, its ego-x distance, left / straight /
right offered, traffic light.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from kitti_lang.errors import ModelError
from kitti_lang.waypoint import checkpoint, goalmap
from kitti_lang.waypoint.inputs import InputError, as_index_batch, pooled
from kitti_lang.language.tokens import TOKENS
from kitti_lang.waypoint.snap import RoadSnapper, SnapSettings

TOKEN_INDEX = {t: i for i, t in enumerate(TOKENS)}


@dataclass(frozen=True)
class SceneInfo:
    """The scene head's reading of one BEV (probabilities in [0, 1])."""

    junction_ahead: float
    junction_dist_m: float  # ego-frame x of the junction centre (meaningful when junction_ahead is high)
    left: float
    straight: float
    right: float
    traffic_light: float

    def as_dict(self) -> dict:
        return {k: round(float(getattr(self, k)), 4) for k in
                ("junction_ahead", "junction_dist_m", "left", "straight", "right", "traffic_light")}

    def as_perception(self) -> dict:
        """Keyword arguments of the replay pointer's ``Perception`` (``Perception(**scene.as_perception())``)."""
        return {"junction": self.junction_ahead, "junction_dist_m": self.junction_dist_m, "left": self.left,
                "straight": self.straight, "right": self.right, "light": self.traffic_light}


@dataclass(frozen=True)
class Prediction:
    waypoint_ego: np.ndarray  # (2,) metres, ego frame (x forward, y left)
    sigma: np.ndarray  # (2,) metres (CNN-D's Gaussian; for ED the goal region's spread)
    scene: SceneInfo
    token: str
    model: str
    candidates: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # ED: all goals found (K, 2)
    mean_ego: np.ndarray | None = None  # CNN-D: the network's mean before road snapping (None: not snapped)


def _check_token(token: str) -> str:
    if token not in TOKENS:
        raise InputError(f"unknown behaviour token {token!r}; expected one of {' '.join(TOKENS)}")
    return token


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


class WaypointPredictor:
    """A loaded network. ``input_kind`` says which BEV it reads: ``semantic`` ((H, W) channel image) or
    ``occupancy`` ((2, H, W) masks, Baseline 1)."""

    def __init__(self, net, settings, spec, record: dict | None = None, path: Path | None = None, threads: int = 1):
        import torch

        self.net = net.eval()
        self.settings = settings
        self.spec = spec
        self.record = record or {}
        self.path = path
        self.threads = threads
        self._torch = torch
        m = settings.model
        self.name = m.name
        self.input_kind = m.input
        self.scale = m.waypoint_scale_m
        self._factor = m.downsample * m.stem_stride
        self._centres = goalmap.cell_centres(spec, self._factor) if m.architecture == "ed" else None
        #: road snapping of CNN-D's mean (semantic input only; ED picks goals from its own map)
        self.snap = SnapSettings(enabled=m.architecture == "cnn-d" and m.input == "semantic")
        self._last_snapper: tuple[np.ndarray, RoadSnapper] | None = None  # the replay asks several times per BEV
        self._last_encoded: tuple[np.ndarray, object] | None = None  # the same for the network (_encoded)
        from kitti_lang.waypoint import nets

        self._last_goals: tuple[object, np.ndarray] | None = None  # ED: the goals of the last output (_from_map)
        self._fast = nets.compile_eval(self.net)  # single-BEV inference without module dispatch (same numbers)

    @classmethod
    def load(cls, model: str = "cnn-d", path: str | Path | None = None, threads: int = 1) -> "WaypointPredictor":
        """Load a checkpoint folder (default: the shipped one of ``model``). ``threads`` sets torch's intra-op
        threads for this process (1-2 keeps a BEV within a few milliseconds on a CPU)."""
        import torch

        from kitti_lang.waypoint.nets import build

        folder = Path(path) if path is not None else checkpoint.default_dir(model)
        state, settings, spec, record = checkpoint.load(folder)
        if path is None and settings.model.name != model:
            raise ModelError(f"{folder}: holds model {settings.model.name!r}, not {model!r}")
        net = build(settings.model, spec.shape)
        try:
            net.load_state_dict(state)
        except RuntimeError as e:
            raise ModelError(f"{folder}/model.pt: weights do not fit the {settings.model.name} network in config.json "
                             f"({str(e).splitlines()[0]})") from None
        torch.set_num_threads(max(1, int(threads)))
        return cls(net, settings, spec, record, folder, threads)

    # ---- inference ---------------------------------------------------------------------------------------
    def predict(self, bev: np.ndarray, token: str) -> Prediction:
        """One BEV ((H, W) channel image; ``occupancy`` models: (2, H, W) masks), one token."""
        return self._predict(as_index_batch(bev, self.input_kind, self.spec.shape), [token])[0]

    def predict_batch(self, bevs: np.ndarray, tokens) -> list[Prediction]:
        """B BEVs (a leading batch axis: (B, H, W), or (B, 2, H, W) for ``occupancy``) with B tokens."""
        return self._predict(as_index_batch(bevs, self.input_kind, self.spec.shape, batch=True), tokens)

    def _predict(self, idx: np.ndarray, tokens) -> list[Prediction]:
        tokens = [_check_token(t) for t in ([tokens] if isinstance(tokens, str) else list(tokens))]
        if len(idx) != len(tokens):
            raise InputError(f"predict_batch: {len(idx)} BEVs but {len(tokens)} tokens")
        torch = self._torch
        with torch.inference_mode():
            if self.settings.model.architecture == "cnn-d":
                tok = torch.tensor([[TOKEN_INDEX[t]] for t in tokens])
                if len(idx) == 1:  # the network's forward, with the encoding of the last BEV reused
                    f = self._encoded(idx)
                    (mu, sigma), scene = self._head(f, tok), self._scene_out(f)
                else:
                    mu, sigma, scene = self.net(self._input(idx), tok, pooled=True)
                mu, sigma = mu[:, 0].numpy() * self.scale, sigma[:, 0].numpy() * self.scale
                scene = scene.numpy()
                return [self._gaussian(idx[b], mu[b], sigma[b], self._scene(scene[b]), tokens[b])
                        for b in range(len(tokens))]
            out = self._encoded(idx) if len(idx) == 1 else self.net(self._input(idx), pooled=True)
            logits, scene = out
            prob = _sigmoid(logits[:, 0].numpy())
            scene = scene.numpy()
        key = out if len(idx) == 1 else None
        return [self._from_map(prob[b], scene[b], tokens[b], key) for b in range(len(tokens))]

    def _encoded(self, idx: np.ndarray):
        """One BEV's (``idx``: (1, H, W)) encoder feature (CNN-D; its forward is ``head`` and ``scene`` on it) or
        the ED network's whole output (goal-map logits, scene), computed once per BEV: the replay asks for
        several tokens on one BEV (its token, the four alternatives, the next token after a pointer event), and
        the same computation on the same input gives the same numbers, so the last result is reused while the
        BEV is the same. Call inside ``inference_mode``."""
        last = self._last_encoded
        if last is not None and np.array_equal(last[0], idx):
            return last[1]
        x = self._input(idx)
        fast = self._eval_forward()
        if self.settings.model.architecture == "cnn-d":
            out = fast.encode(x) if fast is not None else self.net.encode(x, pooled=True)
        else:
            out = fast.ed(x) if fast is not None else self.net(x, pooled=True)
        self._last_encoded = (np.array(idx, copy=True), out)
        return out

    def _eval_forward(self):
        """The network's forward without module dispatch (the same numbers, see
        :class:`kitti_lang.waypoint.nets.EvalForward`), or None where it does not apply (train mode, or a network
        :func:`nets.eval_ready` refused)."""
        return None if self.net.training else self._fast

    def _head(self, f, tok):
        """``net.head(f, tok)``."""
        fast = self._eval_forward()
        return fast.head(f, tok) if fast is not None else self.net.head(f, tok)

    def _scene_out(self, f):
        """``net.scene(f)``."""
        fast = self._eval_forward()
        return fast.scene(f) if fast is not None else self.net.scene(f)

    def predict_tokens(self, bev: np.ndarray, tokens) -> list[Prediction]:
        """One BEV, several tokens: the map is encoded once."""
        torch = self._torch
        tokens = [_check_token(t) for t in tokens]
        idx = as_index_batch(bev, self.input_kind, self.spec.shape)
        with torch.inference_mode():
            if self.settings.model.architecture == "cnn-d":
                f = self._encoded(idx)
                mu, sigma = self._head(f, torch.tensor([[TOKEN_INDEX[t] for t in tokens]]))
                scene = self._scene(self._scene_out(f)[0].numpy())
                mu, sigma = mu[0].numpy() * self.scale, sigma[0].numpy() * self.scale
                return [self._gaussian(idx[0], mu[k], sigma[k], scene, t) for k, t in enumerate(tokens)]
            out = self._encoded(idx)
            logits, sc = out
            prob = _sigmoid(logits[0, 0].numpy())
            sc = sc[0].numpy()
        return [self._from_map(prob, sc, t, out) for t in tokens]

    def predict_grid(self, bevs: np.ndarray, tokens=TOKENS, batch: int = 64) -> dict[str, np.ndarray]:
        """Every BEV of a batch (leading B axis) with every token (evaluation): ``waypoint`` (B, T, 2) and
        ``sigma`` (B, T, 2) in metres, ``scene`` (B, 6) = [junction_ahead, junction_dist_m, left, straight,
        right, traffic_light]. CNN-D waypoints are road-snapped as in :meth:`predict`."""
        torch = self._torch
        tokens = [_check_token(t) for t in tokens]
        idx_all = as_index_batch(bevs, self.input_kind, self.spec.shape, batch=True)
        B, T = len(idx_all), len(tokens)
        wp, sg, sc = np.zeros((B, T, 2)), np.zeros((B, T, 2)), np.zeros((B, 6))
        tok = torch.tensor([TOKEN_INDEX[t] for t in tokens])
        for k in range(0, B, batch):
            x = self._input(idx_all[k:k + batch])
            n = x.shape[0]
            with torch.inference_mode():
                if self.settings.model.architecture == "cnn-d":
                    mu, sigma, scene = self.net(x, tok.expand(n, T), pooled=True)
                    wp[k:k + n], sg[k:k + n] = mu.numpy() * self.scale, sigma.numpy() * self.scale
                    scene = scene.numpy()
                    if self.snap.enabled:
                        for b in range(n):
                            snapper = self._snapper(idx_all[k + b])
                            wp[k + b] = [snapper(w) for w in wp[k + b]]
                else:
                    logits, scene = self.net(x, pooled=True)
                    prob, scene = _sigmoid(logits[:, 0].numpy()), scene.numpy()
                    spread = 0.5 * self._factor * self.spec.resolution
                    for b in range(n):
                        cands, _ = goalmap.extract_goals(prob[b], self._centres)
                        light = float(_sigmoid(scene[b, 4]))
                        for j, t in enumerate(tokens):
                            wp[k + b, j] = cands[goalmap.select_goal(cands, t, light)]
                        sg[k + b] = spread
            for b in range(n):
                sc[k + b] = list(self._scene(scene[b]).as_dict().values())
        return {"waypoint": wp, "sigma": sg, "scene": sc}

    def _snapper(self, label_img: np.ndarray) -> RoadSnapper | None:
        """The road snapper of one BEV (None: snapping off); the last one is reused while the BEV is the same
        (a replay step predicts its token, the four alternatives and, after a pointer event, the next token)."""
        if not self.snap.enabled:
            return None
        last = self._last_snapper
        if last is not None and last[1].settings == self.snap and np.array_equal(last[0], label_img):
            return last[1]
        snapper = RoadSnapper(label_img, self.spec, self.snap)
        self._last_snapper = (np.array(label_img, copy=True), snapper)
        return snapper

    def _gaussian(self, label_img, mu, sigma, scene: SceneInfo, token: str) -> Prediction:
        mean = np.asarray(mu, np.float64)
        snapper = self._snapper(label_img)
        if snapper is None:
            return Prediction(mean, np.asarray(sigma, np.float64), scene, token, self.name)
        return Prediction(snapper(mean), np.asarray(sigma, np.float64), scene, token, self.name, mean_ego=mean)

    def _input(self, idx: np.ndarray):
        return self._torch.from_numpy(pooled(idx, self.input_kind, self.settings.model.downsample))

    def _scene(self, out: np.ndarray) -> SceneInfo:
        p = _sigmoid(out[:5])
        return SceneInfo(float(p[0]), float(out[5] * self.scale), float(p[1]), float(p[2]), float(p[3]), float(p[4]))

    def _from_map(self, prob: np.ndarray, scene_out: np.ndarray, token: str, key=None) -> Prediction:
        """``key``: the network output ``prob`` was computed from (single-BEV calls): the goals of one output are
        extracted once (a pure function of the map) and each prediction gets its own copy."""
        scene = self._scene(scene_out)
        last = self._last_goals
        if key is not None and last is not None and last[0] is key:
            cands = last[1].copy()
        else:
            cands, _ = goalmap.extract_goals(prob, self._centres)
            self._last_goals = (key, cands.copy()) if key is not None else None
        k = goalmap.select_goal(cands, token, scene.traffic_light)
        spread = np.full(2, 0.5 * self._factor * self.spec.resolution)
        return Prediction(cands[k], spread, scene, token, self.name, cands)
