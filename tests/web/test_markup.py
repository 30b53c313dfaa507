"""Text from files shows as itself in the panel's markdown (the browser test runs it)."""

import shutil

import pytest

from web.commands.edit import default_playbook
from web.editor.files import status_markdown
from web.editor.state import EditorState
from web.markup import code, plain, shorten


def test_html_and_backticks_become_entities():
    assert plain("<b>&'\"`") == "&lt;b&gt;&amp;&#x27;&quot;&#96;"
    assert code("`x`") == "<code>&#96;x&#96;</code>"


def test_links_emphasis_and_table_cells_are_escaped():
    assert plain("[a](javascript:x) *b* c|d") == "\\[a\\](javascript:x) \\*b\\* c\\|d"
    assert plain("sub_roles.WAIT") == "sub_roles.WAIT"  # names read as they are


def test_long_names_are_cut_for_display():
    assert shorten("x" * 500) == "x" * 79 + "…" and len(shorten("x" * 500)) == 80
    assert shorten("short.yaml") == "short.yaml"


@pytest.fixture
def state(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    return EditorState.open(path)


def test_status_never_carries_raw_markup(state):
    state.say('<img src=x onerror="alert(1)"> and `code`')
    text = status_markdown(state)
    assert "<img" not in text and "`" not in text
    assert "&lt;img src=x onerror=&quot;alert(1)&quot;&gt;" in text
