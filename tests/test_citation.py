"""LICENSE, CITATION.cff and pyproject.toml name one licence, one version and the same authors.

CITATION.cff is checked against the Citation File Format 1.2.0 by its required keys, the keys it
allows and the types of the parts used here (the schema itself is not shipped with the repository).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CFF = ROOT / "CITATION.cff"
LICENCE = "BSD-3-Clause"
AUTHORS = "the frontpile developers"

#: the top-level keys of CFF 1.2.0
CFF_KEYS = {"abstract", "authors", "cff-version", "commit", "contact", "date-released", "doi", "identifiers",
            "keywords", "license", "license-url", "message", "preferred-citation", "references", "repository",
            "repository-artifact", "repository-code", "title", "type", "url", "version"}
#: the keys of a CFF 1.2.0 person (an entity has "name" instead of the name parts)
PERSON_KEYS = {"address", "affiliation", "alias", "city", "country", "email", "family-names", "fax",
               "given-names", "name-particle", "name-suffix", "orcid", "post-code", "region", "tel", "website"}
ENTITY_KEYS = {"address", "alias", "city", "country", "date-end", "date-start", "email", "fax", "location",
               "name", "orcid", "post-code", "region", "tel", "website"}


def _cff() -> dict:
    return yaml.safe_load(CFF.read_text(encoding="utf-8"))


def _check_authors(authors, where):
    assert isinstance(authors, list) and authors, f"{where}: authors must be a non-empty list"
    for a in authors:
        keys = set(a)
        if "name" in keys:
            assert keys <= ENTITY_KEYS, f"{where}: entity keys {keys - ENTITY_KEYS} are not CFF 1.2.0"
        else:
            assert "family-names" in keys, f"{where}: a person needs family-names: {a}"
            assert keys <= PERSON_KEYS, f"{where}: person keys {keys - PERSON_KEYS} are not CFF 1.2.0"
        assert all(isinstance(v, str) and v.strip() for v in a.values()), f"{where}: empty or non-text field in {a}"


def test_citation_file_is_cff_1_2_0():
    cff = _cff()
    assert cff["cff-version"] == "1.2.0"
    for key in ("message", "title", "authors"):
        assert key in cff, f"CITATION.cff lacks the required key {key}"
    assert set(cff) <= CFF_KEYS, f"CITATION.cff has keys CFF 1.2.0 does not know: {set(cff) - CFF_KEYS}"
    assert cff["type"] == "software"
    _check_authors(cff["authors"], "CITATION.cff")
    assert [a.get("name") for a in cff["authors"]] == [AUTHORS]


def test_citation_names_the_licence_and_version_pyproject_has():
    cff = _cff()
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert cff["license"] == project["license"] == LICENCE
    assert str(cff["version"]) == project["version"]
    assert [a["name"] for a in project["authors"]] == [AUTHORS]
    assert project["license-files"] == ["LICENSE"]


def test_licence_file_is_bsd_3_clause_of_the_developers():
    text = (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("BSD 3-Clause License")
    assert f"Copyright (c) {AUTHORS}" in text
    assert "Neither the name of the copyright holder nor the names of its" in text  # the third clause


def test_citation_references_the_paper_with_its_authors_and_no_invented_venue():
    refs = _cff()["references"]
    paper = next(r for r in refs if r["title"].startswith("Closely piling up of multiple adhesive fronts"))
    assert paper["type"] == "article"
    _check_authors(paper["authors"], "CITATION.cff reference")
    assert [a["family-names"] for a in paper["authors"]] == ["Cao", "Yao", "Chen"]
    assert all("Zhejiang University" in a["affiliation"] for a in paper["authors"])
    assert not {"journal", "doi", "year", "volume", "pages", "conference"} & set(paper)
