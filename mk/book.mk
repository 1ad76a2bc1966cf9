# mk/book.mk -- the woven book: every chapter and the reproduction
# report woven into one offline site under $(B)/book/, checked page by page
# in headless Chromium by make check.  Included by the Makefile; $(B),
# $(DATA), $(FIG), $(QUALITY), $(CHAPTERS), $(FIGURES) and $(CHECKS) come
# from it.
#
#   make book        $(B)/book/index.html, one page per chapter, paper.html,
#                    guide.html (instructor/README.md)
#   make check-book  build the book and run only its browser check (TAP)
#
# A chapter's check tables are the checks/NAME.tsv its chapters/NN-slug.mk
# adds to CHECKS; its figures are Markdown images relative to the chapter,
# ![caption](../figures/quick/NAME.png), shown from $(FIG) (the quality being
# built) and copied into the book with the SVG beside them.

PKGS += chromium fonts-stix

# The math font: STIX Math (Debian's fonts-stix, SIL Open Font License), an
# OpenType font with a MATH table, which Chromium's MathML layout reads for
# accents, scripts, fractions and radicals.  It is copied into the book, so
# the book stays offline and looks the same on a machine without it.
BOOK_MATH_FONT ?= /usr/share/fonts/opentype/stix-word/STIXMath-Regular.otf

BOOK := $(B)/book
BOOK_TOOLS := $(wildcard src/book/*)
# the paper tier's check tables: the index counts them, the report page weaves
# them, and a chapter page shows their status beside the tier being built
BOOK_PAPER_CHECKS := $(patsubst $(DATA)/%,data/paper/%,$(CHECKS))
BOOK_CHAPTER_PAGES := $(patsubst chapters/%.md,$(BOOK)/%.html,$(CHAPTERS))
BOOK_PAGES := $(BOOK)/index.html $(BOOK_CHAPTER_PAGES) $(BOOK)/paper.html $(BOOK)/guide.html
BOOK_ASSETS := $(BOOK)/book.css $(BOOK)/book-check.js $(BOOK)/fonts/book-math.otf
# check-book.sh takes the book folder from WB_BOOK (a CHECK_TAP entry is one
# word: the Makefile's foreach splits entries at spaces) and the pages from
# its manifest.
export WB_BOOK := $(BOOK)
export WB_FIG := $(FIG)
export WB_MATH_FONT := $(BOOK_MATH_FONT)
BOOK_CHECK := src/book/check-book.sh

.PHONY: book check-book
book: $(BOOK_PAGES) $(BOOK_ASSETS)
	@echo "book: $(words $(BOOK_PAGES)) pages in $(BOOK)/ (open $(BOOK)/index.html)"

# The table of contents: slug, title, one line, check tables per chapter.
$(BOOK)/manifest.tsv: $(CHAPTERS) $(wildcard $(CHAPTERS:.md=.mk)) src/book/manifest.sh | deps
	@mkdir -p $(@D)
	src/book/manifest.sh $(CHAPTERS) > $@.tmp && mv $@.tmp $@

$(BOOK_CHAPTER_PAGES): $(BOOK)/%.html: chapters/%.md $(BOOK)/manifest.tsv $(BOOK_TOOLS) $(FIGURES) $(CHECKS) $(BOOK_PAPER_CHECKS) | deps
	src/book/page.sh chapter $< $@ $(BOOK)/manifest.tsv $(FIG) $(DATA)/checks $(QUALITY)

$(BOOK)/src/index.md: $(BOOK)/manifest.tsv $(CHECKS) $(BOOK_PAPER_CHECKS) $(BOOK_TOOLS)
	@mkdir -p $(@D)
	BOOK_GUIDE=guide.html src/book/index.sh $(BOOK)/manifest.tsv $(QUALITY) $(CHECKS) > $@.tmp && mv $@.tmp $@

# The report page is the paper tier's report, woven from the committed paper
# tables and figures (what the chapters quote), whatever tier the book is
# built at: one verdict, the same as paper.md's.
BOOK_PAPER_FIGURES := $(patsubst $(FIG)/%,figures/paper/%,$(FIGURES))
$(BOOK)/src/paper.md: $(BOOK_PAPER_CHECKS) src/report.sh src/claims.sh chapters/claims.tsv chapters/claim-rules.tsv chapters/errata.tsv tests/paper-numbers.tsv
	@mkdir -p $(@D)
	src/report.sh paper "$(BOOK_PAPER_FIGURES)" $(BOOK_PAPER_CHECKS) > $@.tmp && mv $@.tmp $@

$(BOOK)/index.html: $(BOOK)/src/index.md $(BOOK)/manifest.tsv $(BOOK_TOOLS) | deps
	src/book/page.sh index $< $@ $(BOOK)/manifest.tsv $(FIG) $(DATA)/checks $(QUALITY)

# The instructor's guide, a page linked from the index.
$(BOOK)/guide.html: instructor/README.md $(CHAPTERS) $(BOOK)/manifest.tsv $(BOOK_TOOLS) | deps
	src/book/page.sh guide $< $@ $(BOOK)/manifest.tsv $(FIG) $(DATA)/checks $(QUALITY)

$(BOOK)/paper.html: $(BOOK)/src/paper.md $(BOOK)/manifest.tsv $(BOOK_TOOLS) | deps
	src/book/page.sh report $< $@ $(BOOK)/manifest.tsv $(FIG) $(DATA)/checks $(QUALITY)

$(filter-out $(BOOK)/fonts/%,$(BOOK_ASSETS)): $(BOOK)/%: src/book/%
	@mkdir -p $(@D)
	cp $< $@

$(BOOK_MATH_FONT): | deps
	@test -f $@ || { echo "book: no math font $@ (make deps installs fonts-stix)" >&2; exit 1; }
$(BOOK)/fonts/book-math.otf: $(BOOK_MATH_FONT) | deps
	@mkdir -p $(@D)
	cp $< $@.tmp && mv $@.tmp $@

# The browser check: make check builds the book first, then runs it with
# the other TAP commands.
# test-book.sh tests the machinery itself on fixture chapters, a good one
# and one with a defect of each kind the browser check must catch.
check: book
CHECK_TAP += $(BOOK_CHECK) src/book/test-book.sh
# the index, the report page, paper.md and the chapter pages count the same tier
CHECK_TAP += tests/test-book-tiers.sh
check-book: book figures
	@$(BOOK_CHECK)
	@src/book/test-book.sh

# The product's words (tests/lint-process-words.sh): chapters, instructor
# notes, README and the report written from this build's check tables speak
# of the physics and the code, not of how the work was organised.
export WB_CHECK_TABLES := $(CHECKS)
export WB_QUALITY := $(QUALITY)
CHECK_TAP += tests/lint-process-words.sh

# How much prose and code each chapter holds on its physics path (Part I)
# and in Part II (tests/chapter-lines.sh): make check prints the table and
# writes it to $(B)/chapter-lines.md; `make chapter-lines` prints it alone.
export WB_LINES := $(B)/chapter-lines.md
CHECK_TAP += tests/chapter-lines.sh
.PHONY: chapter-lines
chapter-lines:
	@tests/chapter-lines.sh --table $(CHAPTERS)
