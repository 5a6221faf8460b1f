"""Plots of real-looking maps: coincident nodes stay visible, labels stay inside."""
from __future__ import annotations

import numpy as np

from uvcheck.maps import TopoMap
from uvcheck.maps.plot import coincident_groups, map_figure, plot_map


def two_sided_rows() -> TopoMap:
    """Two polytunnel rows whose two sides share a place (r1_a/r1_b), a long name at the
    right edge and one at the top."""
    m = TopoMap("rows")
    m.add_node("dock_0", 0, 0)
    for row, y in (("r1", 0.0), ("r2", 3.0)):
        m.add_node(f"{row}_a", 10, y)
        m.add_node(f"{row}_b", 10, y)     # the other side of the row, same place
        m.add_edge("dock_0", f"{row}_a", 20, both_ways=True)
        m.add_edge(f"{row}_a", f"{row}_b", 1, both_ways=True)
    m.add_node("a_rather_long_waypoint_name_far_right", 20, 1.5)
    m.add_node("top_of_the_map", 5, 6)
    m.add_edge("r1_a", "a_rather_long_waypoint_name_far_right", 10, both_ways=True)
    m.add_edge("r2_a", "top_of_the_map", 10, both_ways=True)
    m.start = "dock_0"
    m.tasks = ["r1_a", "r1_b", "r2_a", "r2_b"]
    return m


def test_coincident_nodes_are_found_and_drawn_apart(tmp_path):
    m = two_sided_rows()
    assert coincident_groups(m, 0.01) == [["r1_a", "r1_b"], ["r2_a", "r2_b"]]
    fig = map_figure(m)
    ax = fig.axes[0]
    offsets = np.vstack([c.get_offsets() for c in ax.collections if len(c.get_offsets())])
    drawn = {tuple(np.round(p, 6)) for p in offsets}
    assert len(drawn) == len(m.nodes)  # every node has a marker of its own
    assert (m.nodes["r1_a"].x, m.nodes["r1_a"].y) == (10.0, 0.0)  # the map is not changed
    assert plot_map(m, tmp_path / "rows.png").stat().st_size > 0


def test_labels_stay_inside_the_plot_area():
    fig = map_figure(two_sided_rows())
    ax = fig.axes[0]
    renderer = fig.canvas.get_renderer()
    box = ax.get_window_extent(renderer)
    labels = [t for t in ax.texts if t.get_text()]
    assert {t.get_text() for t in labels} >= {"a_rather_long_waypoint_name_far_right",
                                              "top_of_the_map", "r1_a", "r1_b"}
    for label in labels:
        extent = label.get_window_extent(renderer)
        assert box.x0 <= extent.x0 and extent.x1 <= box.x1, label.get_text()
        assert box.y0 <= extent.y0 and extent.y1 <= box.y1, label.get_text()


def test_a_tour_lost_in_a_large_map_gets_its_own_panel_with_named_stops():
    """A walk of three stops in a corner of a 130 m map: at the map's scale its arrows and
    numbers overlapped and, beyond 60 nodes, no stop was named. The tour gets a panel of
    its own, its stops named; a tour over the whole map stays in one panel."""
    from uvcheck.maps.model import TopoMap
    from uvcheck.maps.plot import map_figure
    m = TopoMap("large")
    for k in range(70):  # a corridor of waypoints, 130 m long
        m.add_node(f"w{k}", 0.0, 130.0 * k / 69)
        if k:
            m.add_edge(f"w{k - 1}", f"w{k}", 5.0, both_ways=True)
    for name, x, y in (("dock", 1.0, 0.0), ("a", 2.0, 1.0), ("b", 3.0, 0.5)):
        m.add_node(name, x, y)
        m.add_edge("w0", name, 5.0, both_ways=True)
    m.start, m.tasks = "dock", ["a", "b"]
    fig = map_figure(m, difficulty={"a": 0.0, "b": 2.0}, tour=["dock", "a", "b"])
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["large", "the tour, enlarged"]
    zoom_texts = {t.get_text() for t in panels[1].texts}
    assert {"dock", "a", "b", "1", "2"} <= zoom_texts
    assert not {"1", "2"} & {t.get_text() for t in panels[0].texts}  # no numbers on the map
    whole = map_figure(m, difficulty={"a": 0.0, "b": 2.0}, tour=["dock", "a", "w69"])
    assert [ax.get_title() for ax in whole.axes if ax.get_title()] == ["large"]
