"""The pins on the arc meshes, handed from link to link, and their friction couples carried across the joints
(``engines.mujoco.pins``): MuJoCo's collision on the overlap against the natural arc it continues, the owner against
the unloaded shell's geometry, and the hinge forces against the couple's closed form."""

import math

import mujoco
import numpy as np
import pytest

from mjsnap.engines.mujoco.build import build_mjcf
from mjsnap.engines.mujoco.contacts import ContactIndex, ContactSnapshot
from mjsnap.engines.mujoco.layout import ARC_FACES, ARC_OVERLAP, ModelLayout
from mjsnap.engines.mujoco.pins import PinOwners
from mjsnap.params import RunParams
from mjsnap.scenario import Opening


def _model(phi: float = 0.6, psi: float = 0.35):
    params = RunParams.of(Opening.from_over_pi(phi, psi))
    layout = ModelLayout.of(params)
    model = mujoco.MjModel.from_xml_string(build_mjcf(params))
    data = mujoco.MjData(model)
    index = ContactIndex.of(model, layout, params.scenario.roles)
    return params, layout, model, data, index


def _place(model, params, pin: str, s: float, reach: float) -> None:
    """The pin's centre ``reach`` from the unloaded arc's centre, at the arc's angle s (s > 0 right)."""
    centre = np.array([0.0, math.cos(params.opening.psi)])
    model.geom_pos[model.geom(pin).id][:2] = centre + reach * np.array([math.sin(s), -math.cos(s)])


def _idle(index: ContactIndex) -> ContactSnapshot:
    k = len(index.roles)
    return ContactSnapshot(np.zeros(k, bool), np.full((k, 2), np.nan), np.full(k, np.nan), np.zeros(k), np.zeros(k),
                           np.zeros(k), np.full((k, 2), np.nan), np.full((k, 2), np.nan), 0.0)


def test_each_pin_has_one_pair_aimed_at_the_link_under_it():
    params, layout, model, _, _ = _model()
    for pin in ("pin_left", "pin_right"):
        pairs = [i for i in range(model.npair) if model.geom(model.pair_geom1[i]).name == pin]
        assert len(pairs) == 1
        side = "r" if pin == "pin_right" else "l"
        assert model.geom(model.pair_geom2[pairs[0]]).name == layout.arc_name(side, layout.corner_link)


def test_past_its_joint_a_links_arc_goes_on_where_the_next_links_is():
    """With the pair kept on the corner link, a pin carried along the unloaded shell at a depth d across the joint
    and on over the overlap (``ARC_OVERLAP``) meets one contact, at its depth within the faces' sag (h/ARC_FACES)²/8 and
    with the arc's radial normal within half a face's angle: the overlap is the natural arc continued."""
    params, layout, model, data, _ = _model()
    pin, depth = model.geom("pin_right").id, 1e-6
    own = layout.link_angles[layout.corner_link]   # the overlap is a share of the link's own arc
    h = max(layout.link_angles)
    reach = float(np.linalg.norm(model.geom_pos[pin][:2] - [0.0, math.cos(params.opening.psi)])) - depth
    joint = float(np.cumsum(layout.link_angles)[layout.corner_link])
    for s in np.linspace(joint - 0.3 * own, joint + 0.95 * ARC_OVERLAP * own, 97):
        _place(model, params, "pin_right", s, reach)
        mujoco.mj_forward(model, data)
        contacts = [i for i in range(data.ncon) if data.contact.geom[i][0] == pin]
        assert len(contacts) == 1
        c = data.contact[contacts[0]]
        assert abs(-c.dist - depth) <= (h / ARC_FACES) ** 2 / 8 + 1e-9
        tilt = abs(math.remainder(math.atan2(c.frame[0], -c.frame[1]) - s + math.pi, 2 * math.pi))
        assert tilt <= 0.5 * h / ARC_FACES + 1e-9


@pytest.mark.parametrize("pin", ["pin_left", "pin_right"])
def test_a_pin_is_handed_to_the_link_whose_arc_spans_it(pin):
    """``follow`` walks the chain to the link over the pin, which at the reset pose is the unloaded shell's link at
    the pin's angle (``ModelLayout.link_under``), on either side and across several links at once."""
    params, layout, model, data, index = _model()
    owners = PinOwners.of(model, layout, index)
    pair = next(i for i in range(model.npair) if model.geom(model.pair_geom1[i]).name == pin)
    sign = 1.0 if pin == "pin_right" else -1.0
    reach = float(np.linalg.norm(model.geom_pos[model.geom(pin).id][:2] - [0.0, math.cos(params.opening.psi)]))
    starts, h = layout.link_starts, layout.link_angles[layout.corner_link]
    tip = starts[-1] + layout.link_angles[-1]
    for s in [starts[layout.corner_link] + f * h for f in (0.01, 0.3, 1.1, 2.5, 6.2, -0.6, -1.7)] + [
            tip - 0.2 * h, tip + 0.2 * h, 0.3 * starts[1]]:
        _place(model, params, pin, sign * s, reach)
        mujoco.mj_forward(model, data)
        owners.follow(model, data, _idle(index))
        expected = layout.arc_name(*layout.link_under(*model.geom_pos[model.geom(pin).id][:2]))
        assert model.geom(model.pair_geom2[pair]).name == expected, s
    assert not data.qfrc_applied.any()   # nothing touches: no couple


def test_the_couple_across_a_joint_is_half_from_either_side():
    """A pin's friction F_t on the outer surface is a couple C = τ F_t about the centreline (n × t = −1 here).  Link
    k's contact puts it into the hinges inward of k; the hat moves (λ − ½) C across k's outer joint, and from link
    k + 1, (½ − λ) C back: just before the joint (λ → 1) the joint's hinge carries +C/2, just after (λ → 0)
    C − C/2 = C/2 (its own contact's C less the share).  Only that one hinge is loaded."""
    params, layout, model, data, index = _model()
    owners = PinOwners.of(model, layout, index)
    slot = index.obstacle_slot[model.geom("pin_right").id]
    snapshot = _idle(index)
    snapshot.active[slot] = True
    snapshot.normal[slot], snapshot.tangent[slot] = (0.0, -1.0), (-1.0, 0.0)   # n × t = 0·0 − (−1)(−1) = −1
    snapshot.tangential_force[slot] = 0.04
    couple = layout.capsule_radius * 0.04
    reach = float(np.linalg.norm(model.geom_pos[model.geom("pin_right").id][:2] - [0.0, math.cos(params.opening.psi)]))
    k = layout.corner_link
    joint = float(np.cumsum(layout.link_angles)[k])
    hinge = int(model.jnt_dofadr[model.joint(f"hinge_r{k + 1}").id])
    carried = []
    for s, through_own in ((joint - 1e-6, 0.0), (joint + 1e-6, couple)):
        _place(model, params, "pin_right", s, reach)
        mujoco.mj_forward(model, data)
        owners.follow(model, data, snapshot)
        assert np.count_nonzero(data.qfrc_applied) == 1
        carried.append(through_own + data.qfrc_applied[hinge])
    assert carried == pytest.approx([0.5 * couple] * 2, rel=1e-3)
    # mid-link, no share moves: the couple is all the owner's, as MuJoCo applies it
    _place(model, params, "pin_right", joint + 0.5 * layout.link_angles[k + 1], reach)
    mujoco.mj_forward(model, data)
    owners.follow(model, data, snapshot)
    assert np.abs(data.qfrc_applied).max() < 1e-3 * couple


def test_on_the_facets_every_facet_keeps_its_pair_and_nothing_is_handed():
    from mjsnap.engines.mujoco.numerics import Numerics

    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), numerics=Numerics(pin_surface="facets"))
    layout = ModelLayout.of(params)
    model = mujoco.MjModel.from_xml_string(build_mjcf(params))
    index = ContactIndex.of(model, layout, params.scenario.roles)
    assert PinOwners.of(model, layout, index) is None
    pin = model.geom("pin_right").id
    assert sum(int(model.pair_geom1[i]) == pin for i in range(model.npair)) == layout.segments * layout.facets


@pytest.mark.parametrize("speed_factor", [1.0, 4.0])
def test_a_pin_is_handed_on_before_it_leaves_the_overlap(monkeypatch, speed_factor):
    """``ARC_OVERLAP``: between two control steps a pin may slide past its link's joint onto the overlap, and must be
    handed on before it runs off it.  Over the insertion at (0.35, 0.6) and the snap at (0.3, 0.6), μ_e 0.1 (the
    corners fastest into the cavity), at the default speed and four times it, the farthest a pin in contact got past
    its link's arc before it was handed on is a small share of the overlap (measured 0.003 and 0.050 of a link's arc
    at the default speed, 0.015 and 0.054 at four times it, against the overlap's 0.5)."""
    import dataclasses

    from mjsnap.pipeline import run
    from mjsnap.scenario import Friction

    farthest = [0.0]
    follow = PinOwners.follow

    def watched(self, model, data, snapshot):
        for pin in (p for p in self.pins if snapshot.active[p.slot]):   # in contact: where the surface matters
            j = pin.owner
            past = abs(self._angle(data, j, data.geom_xpos[pin.geom])) - self.half_angle[j]
            farthest[0] = max(farthest[0], past / (2 * self.half_angle[j]))
        follow(self, model, data, snapshot)

    monkeypatch.setattr(PinOwners, "follow", watched)
    for psi, mu_e in ((0.35, 0.2), (0.3, 0.1)):
        params = RunParams.of(Opening.from_over_pi(0.6, psi), friction=Friction(0.2, mu_e, None), until="snap",
                              cavity_radius=1.0).to_plate()
        params = params.with_changes(loading=dataclasses.replace(params.loading, speed=speed_factor * params.loading.speed))
        assert run(params).status.value == "snapped_in"
    assert 0.0 < farthest[0] < 0.5 * ARC_OVERLAP
