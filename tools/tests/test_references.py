"""Citations users can follow: no file of the project names the papers by the project's own
file names for them (a three-digit paper number, the specification file that is not in the
repository), the four papers' titles are in doc/references.md and the README, and the first
lines of the README and the docs say which EDEM this is. Random-number seeds (--seed,
seed=2003, "random seed") are not references and are allowed."""
import pathlib
import re
import subprocess

import pytest

from edemgen import papers

ROOT = pathlib.Path(__file__).resolve().parents[2]

# Written so that this file does not match itself: [e], [s], ['] and \. stand for the plain text.
FILE_REFERENCE = re.compile(r"seed ?[0-9]{3}|seeds [0-9]|SPEC\.md|th[e] seed[s]|seed[']s|seeds[']"
                            r"|\bth[e] seed\b(?!\s*(?:of|for|value|number|=|\())"
                            r"|\bseed (?:papers?|eq\.|equations?|fig\.|figures?|scenes?|formula)", re.I)
RANDOM_SEED_BEFORE = re.compile(r"(?:--|random[ _-]?)$", re.I)


def file_references(text):
    """The references to a paper by its file name in text: (line number, line) of each,
    random-number seeds left out (a match right after '--' or 'random ')."""
    found = []
    for number, line in enumerate(text.splitlines(), start=1):
        for match in FILE_REFERENCE.finditer(line):
            if not RANDOM_SEED_BEFORE.search(line[:match.start()]):
                found.append((number, line.strip()))
                break
    return found


def tracked_files():
    try:
        done = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: no list of tracked files")
    return [ROOT / name for name in done.stdout.decode().split("\0") if name]


def test_the_check_catches_a_planted_reference_and_allows_random_seeds():
    planted = "see " + "seed" + " 000 eq. 5"      # split so that this file passes its own check
    assert file_references(planted) == [(1, planted)]
    assert file_references("as in the " + "seeds, K_N = k_en + k_pn")
    assert file_references("the " + "seed" + "'s 3 Hz sine")
    assert file_references("the physics are in " + "SPEC" + ".md")
    for allowed in ("--seed " + "2003", "random seed " + "1234", "seed=2003", "seed: int = parameter(1800)",
                    "rng = np.random.default_rng(scene.seed)", "a fixed seed"):
        assert file_references(allowed) == [], allowed


def test_no_tracked_file_cites_a_paper_by_its_file_name():
    offenders = []
    for path in tracked_files():
        if not path.is_file():
            continue            # deleted in the working tree, not yet committed
        data = path.read_bytes()
        if b"\0" in data:
            continue            # binary (pictures, restart files)
        for number, line in file_references(data.decode("utf-8", errors="replace")):
            offenders.append(f"{path.relative_to(ROOT)}:{number}: {line[:120]}")
    assert not offenders, ("cite the paper by its title and equation (doc/references.md), not by "
                           "the project's file name for it:\n" + "\n".join(offenders))


def words(path):
    return " ".join((ROOT / path).read_text().split())


@pytest.mark.parametrize("path", ["doc/references.md", "README.md"])
def test_the_four_titles_are_listed(path):
    text = words(path)
    for title in papers.ALL:
        assert f'"{title}"' in text, (path, title)


def test_the_first_lines_say_which_edem_this_is():
    paths = ["README.md", "doc/references.md", "src/EDEM/README", "doc/install.md", "doc/architecture.md",
             "tools/README.md", "examples/edem/README.md"]
    for path in paths:
        head = " ".join((ROOT / path).read_text().split("\n\n")[:3])
        head = " ".join(head.split())
        assert "Extended Distinct Element Method" in head, path
        assert "Iwashita and Hakuno" in head and "Meguro and" in head, path
        assert "unrelated" in head and ("commercial" in head or "same name" in head), path
    for page in sorted((ROOT / "doc" / "src").glob("*.rst")):
        description = " ".join(page.read_text().split('Description\n"""""""""""\n')[1].split("\n\n")[0].split())
        assert "Extended Distinct Element Method" in description and "unrelated" in description, page.name
