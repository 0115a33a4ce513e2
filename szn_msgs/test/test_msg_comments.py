"""Every field and constant of every szn_msgs message and action is documented, with a unit.

The rule: every field or constant line carries an inline ``#`` comment; a numeric field
or constant (float, int, uint, byte) ends its comment with its unit in brackets: ``[m]``,
``[m/s]``, ``[rad]``, ``[s]``, ``[N m]``, or ``[-]`` for ids, counts and enumerations.
"""
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1]
MSG_DIR = PACKAGE / 'msg'
UNIT_AT_END = re.compile(r'\[[^\[\]]+\]\s*$')
NUMERIC = re.compile(r'^(float|int|uint|byte|char)\d*(\[\d*\])?\s')


def msg_files() -> list[Path]:
    """Every .msg and .action file of the package (an action's goal, result and feedback
    follow the same rule)."""
    files = sorted(MSG_DIR.glob('*.msg')) + sorted((PACKAGE / 'action').glob('*.action'))
    assert files, f'no .msg files found in {MSG_DIR}'
    return files


def definition_lines(path: Path) -> list[tuple[int, str, str]]:
    """Return (line number, definition, comment) for each non-comment line of a .msg."""
    out = []
    for number, raw in enumerate(path.read_text(encoding='utf-8').splitlines(), start=1):
        stripped = raw.strip()
        if not stripped or stripped.startswith('#') or stripped == '---':
            continue                    # '---' separates an action's goal, result, feedback
        definition, _, comment = raw.partition('#')
        out.append((number, definition.strip(), comment.strip()))
    return out


@pytest.mark.parametrize('path', msg_files(), ids=lambda p: p.stem)
def test_every_field_has_a_comment_with_unit(path: Path) -> None:
    problems = []
    for number, definition, comment in definition_lines(path):
        if not comment:
            problems.append(f'{path.name}:{number}: `{definition}` has no comment')
        elif NUMERIC.match(definition) and not UNIT_AT_END.search(comment):
            problems.append(f'{path.name}:{number}: `{definition}` comment lacks a [unit]')
    assert not problems, '\n'.join(problems)


@pytest.mark.parametrize('path', msg_files(), ids=lambda p: p.stem)
def test_stamped_messages_start_with_header(path: Path) -> None:
    fields = [d for _, d, _ in definition_lines(path) if '=' not in d]
    if any(f.startswith('std_msgs/Header') for f in fields):
        assert fields[0].startswith('std_msgs/Header header'), \
            f'{path.name}: the header must be the first field'


def test_comment_checker_rejects_an_undocumented_field(tmp_path: Path) -> None:
    bad = tmp_path / 'Bad.msg'
    bad.write_text('float64 documented  # a length [m]\nfloat64 bare\nfloat64 no_unit  # x\n')
    found = definition_lines(bad)
    assert [c for _, _, c in found] == ['a length [m]', '', 'x']
    action = tmp_path / 'Bad.action'
    action.write_text('float64 goal  # [m]\n---\nuint8 outcome\n---\n')
    assert [(d, c) for _, d, c in definition_lines(action)] == [('float64 goal', '[m]'),
                                                                ('uint8 outcome', '')]
    assert NUMERIC.match('float64[2] center ') and NUMERIC.match('uint8 SIDE = 1')
    assert not NUMERIC.match('std_msgs/Header header')
    assert not UNIT_AT_END.search('x')
