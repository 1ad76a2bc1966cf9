-- book.lua -- pandoc (2.17) Lua filter that weaves one page of the book.
--
-- Support code for the woven book: explains no physics.
--   * Code blocks holding noweb chunks (<<name>>= ... @) become literate
--     chunks: each is numbered, its name links to the first definition of
--     that name (noweb concatenates definitions with the same name), each
--     <<name>> reference inside the code links to that first definition,
--     and each definition lists where the name is used and where else it is
--     defined.  A reference to an undefined chunk is marked "unresolved".
--   * The first level-1 heading becomes the page title.
--   * Local images are copied into the book (figures/QUALITY/NAME becomes
--     the book's figures/NAME, taken from book-fig, the figures of the
--     quality being built) and an SVG beside a PNG is linked under it.
--   * For chapter pages: a box at the top lists the paper's equation labels
--     (eq:...) the chapter cites, each linked to its first mention and to its
--     check rows; the chapter's check rows follow as a table at the end.
--   * A cross-reference to a section, @sec:label (a pandoc citation; the
--     heading carries {#sec:label}), shows the section's number and links to
--     it, on whatever page of the book the section is: the labels are read
--     from the headings of every chapter (the .md files beside the source).
--   * The number of math elements is written into the metadata (book-math)
--     so the browser check knows how many <math> elements to expect.
-- Metadata read (strings): book-kind (chapter|index|report), book-source
-- (the source .md, images are relative to it), book-out (the book folder),
-- book-fig (figures folder of this quality), book-checks (space-separated
-- check-table paths), book-checks-here (yes: this page shows them; the
-- other parts of a chapter in parts only read them), book-checks-page (the
-- page that shows them).

local stringify = pandoc.utils.stringify

local function meta_string(meta, key)
  local v = meta[key]
  if v == nil then return "" end
  return stringify(v)
end

local function html_escape(s)
  return (s:gsub("&", "&amp;"):gsub("<", "&lt;"):gsub(">", "&gt;"):gsub('"', "&quot;"))
end

local function split_ws(s)
  local t = {}
  for w in s:gmatch("%S+") do t[#t + 1] = w end
  return t
end

local function file_exists(p)
  local f = io.open(p, "rb")
  if f then f:close() return true end
  return false
end

local function copy_file(from, to)
  local f = io.open(from, "rb")
  if not f then return false end
  local data = f:read("a")
  f:close()
  local g = io.open(to, "wb")
  if not g then -- pandoc 2.17 has no make_directory: the shell's mkdir
    local dir = pandoc.path.directory(to)
    os.execute("mkdir -p '" .. dir:gsub("'", "'\\''") .. "'")
    g = assert(io.open(to, "wb"))
  end
  g:write(data)
  g:close()
  return true
end

-- A label cited in the text: eq:name (letters, digits, _ - . inside).
local LABEL = "eq:[%w_%-%.]*[%w]"

local function anchor_id(label)
  return "cite-" .. label:gsub("[^%w_%-]", "-")
end

------------------------------------------------------------------ chunks
-- One parsed chunk definition: name, number, lines (each a list of parts:
-- {text=...} or {ref=name}).

local function parse_code_line(line)
  local parts, pos = {}, 1
  local function add_text(t)
    local last = parts[#parts]
    if last and last.text then last.text = last.text .. t else parts[#parts + 1] = { text = t } end
  end
  while true do
    local s, e, name = line:find("<<(.-)>>", pos)
    if not s then break end
    if s > 1 and line:sub(s - 1, s - 1) == "@" then
      -- @<< escapes a literal <<: keep the text without the @
      add_text(line:sub(pos, s - 2) .. "<<")
      pos = s + 2
    else
      if s > pos then add_text(line:sub(pos, s - 1)) end
      parts[#parts + 1] = { ref = name }
      pos = e + 1
    end
  end
  if pos <= #line then add_text(line:sub(pos)) end
  return parts
end

-- Split a code block into chunk definitions; nil when it holds none.
local function parse_chunks(text)
  local defs, cur = {}, nil
  for line in (text .. "\n"):gmatch("(.-)\n") do
    local name = line:match("^<<(.-)>>=%s*$")
    if name then
      cur = { name = name, lines = {} }
      defs[#defs + 1] = cur
    elseif line:match("^@%s") or line == "@" then
      cur = nil
    elseif cur then
      cur.lines[#cur.lines + 1] = parse_code_line(line)
    end
  end
  if #defs == 0 then return nil end
  return defs
end

-- C-ish highlighting of a text run: comments and string literals.  The
-- state (inside a /* */ comment) carries across runs and lines.
local function highlight(s, st)
  local out, i, n = {}, 1, #s
  local function emit(cls, txt)
    if txt == "" then return end
    if cls then out[#out + 1] = '<span class="' .. cls .. '">' .. html_escape(txt) .. "</span>"
    else out[#out + 1] = html_escape(txt) end
  end
  while i <= n do
    if st.comment then
      local e = s:find("*/", i, true)
      if e then emit("co", s:sub(i, e + 1)); i = e + 2; st.comment = false
      else emit("co", s:sub(i)); i = n + 1 end
    else
      local c1 = s:find("/*", i, true)
      local c2 = s:find("//", i, true)
      local q = s:find('"', i, true)
      local first = math.min(c1 or math.huge, c2 or math.huge, q or math.huge)
      if first == math.huge then emit(nil, s:sub(i)); i = n + 1
      else
        emit(nil, s:sub(i, first - 1))
        if first == c1 then st.comment = true; i = first
        elseif first == c2 then emit("co", s:sub(first)); i = n + 1
        else
          local j = first + 1
          while j <= n do
            local ch = s:sub(j, j)
            if ch == "\\" then j = j + 2
            elseif ch == '"' then break
            else j = j + 1 end
          end
          emit("st", s:sub(first, j)); i = j + 1
        end
      end
    end
  end
  return table.concat(out)
end

-- The chunk definitions of the fenced blocks of a file, in order.
local function file_chunks(path)
  local f = io.open(path, "r")
  if not f then return {} end
  local text = f:read("a")
  f:close()
  local defs, cur = {}, nil
  for line in (text .. "\n"):gmatch("(.-)\n") do
    if line:match("^```") then
      if cur then
        for _, d in ipairs(parse_chunks(table.concat(cur, "\n")) or {}) do defs[#defs + 1] = d end
        cur = nil
      else cur = {} end
    elseif cur then cur[#cur + 1] = line end
  end
  return defs
end

-- The parts of a chapter in parts, chapters/NNa-x.md, chapters/NNb-y.md ...:
-- the files of chapter NN in order; just the source for any other page.
local function chapter_parts(source)
  local dir, n = source:match("^(.-)([0-9]+)[^/0-9][^/]*%.md$")
  if not n or dir:match("[^/]$") then return { source } end
  local parts = {}
  local p = io.popen("ls " .. (dir == "" and "." or dir) .. "/" .. n .. "[!0-9]*.md 2>/dev/null")
  for path in p:lines() do parts[#parts + 1] = path:gsub("^%./", "") end
  p:close()
  return #parts > 0 and parts or { source }
end

local function chunk_pass(doc, labels_seen, source)
  -- pass 1: number the definitions of the whole chapter (all its parts, so
  -- a chunk of another part links to that part's page), find first
  -- definitions and uses
  local blocks = {}        -- code block index -> list of defs
  local first = {}         -- name -> number of its first definition
  local all_defs = {}      -- name -> list of numbers
  local uses = {}          -- name -> list of numbers of chunks using it
  local name_of = {}       -- number -> name
  local page_of = {}       -- number -> the page (slug) of a chunk of another part
  local count = 0
  local nrefs, nunres = 0, 0
  local here = source:match("([^/]+)%.md$")
  local global, offset = {}, nil
  for _, path in ipairs(chapter_parts(source)) do
    local slug = path:match("([^/]+)%.md$")
    if slug == here then offset = #global end
    for _, d in ipairs(file_chunks(path)) do
      global[#global + 1] = d
      d.num = #global
      if slug ~= here then page_of[d.num] = slug end
    end
  end
  if not offset then global, offset = {}, 0 end
  local function note(d)
    name_of[d.num] = d.name
    if not first[d.name] then first[d.name] = d.num; all_defs[d.name] = {} end
    table.insert(all_defs[d.name], d.num)
    for _, parts in ipairs(d.lines) do
      for _, p in ipairs(parts) do
        if p.ref then
          uses[p.ref] = uses[p.ref] or {}
          local u = uses[p.ref]
          if u[#u] ~= d.num then u[#u + 1] = d.num end
        end
      end
    end
  end
  count = offset
  doc.blocks = doc.blocks:walk({
    CodeBlock = function(cb)
      local defs = parse_chunks(cb.text)
      if not defs then return nil end
      for _, d in ipairs(defs) do
        count = count + 1
        d.num = count
      end
      blocks[#blocks + 1] = defs
      -- mark the block so pass 2 finds its defs again
      return pandoc.CodeBlock(cb.text, pandoc.Attr("", { "book-chunk" }, { { "book-chunk-index", tostring(#blocks) } }))
    end
  })
  local nhere = count - offset
  for i = 1, offset do note(global[i]) end
  for _, defs in ipairs(blocks) do for _, d in ipairs(defs) do note(d) end end
  for i = offset + nhere + 1, #global do note(global[i]) end

  local function href(num)
    return (page_of[num] and (page_of[num] .. ".html") or "") .. "#chunk-" .. num
  end
  local function chunk_link(num, label)
    return '<a class="chunk-link" href="' .. href(num) .. '">' .. label .. "</a>"
  end

  -- pass 2: render
  local function render(d)
    local h = {}
    local is_first = first[d.name] == d.num
    h[#h + 1] = '<div class="chunk" id="chunk-' .. d.num .. '" data-chunk-name="' .. html_escape(d.name) .. '">'
    h[#h + 1] = '<div class="chunk-head"><span class="chunk-num">' .. d.num .. '</span> '
      .. '<a class="chunk-name" href="' .. href(first[d.name]) .. '">&#x27E8;' .. html_escape(d.name) .. "&#x27E9;</a>"
      .. (is_first and " &#x2261;" or " +&#x2261;") .. "</div>"
    local st = { comment = false }
    local lines = {}
    for _, parts in ipairs(d.lines) do
      local l = {}
      for _, p in ipairs(parts) do
        if p.ref then
          nrefs = nrefs + 1
          local target = first[p.ref]
          if target then
            l[#l + 1] = '<a class="chunk-ref" href="' .. href(target) .. '" data-chunk-name="' .. html_escape(p.ref) .. '">&#x27E8;'
              .. html_escape(p.ref) .. ' <span class="chunk-refnum">' .. target .. "</span>&#x27E9;</a>"
          else
            nunres = nunres + 1
            l[#l + 1] = '<span class="chunk-ref chunk-unresolved" data-chunk-name="' .. html_escape(p.ref) .. '" title="no chunk of this name is defined">&#x27E8;'
              .. html_escape(p.ref) .. " ?&#x27E9;</span>"
          end
        else
          local txt = highlight(p.text, st)
          -- the first mention of a paper label inside code gets an anchor
          txt = txt:gsub(LABEL, function(lab)
            if labels_seen.anchor[lab] then return lab end
            labels_seen.anchor[lab] = true
            return '<span class="eq-cite" id="' .. anchor_id(lab) .. '">' .. lab .. "</span>"
          end)
          l[#l + 1] = txt
        end
      end
      -- one block per source line, so that a line longer than the column
      -- wraps (book.css) with its continuation indented past the line's own
      -- indentation, instead of running off the page
      local text = table.concat(l)
      local lead = text:match("^ *")
      if text == "" then text = " " end
      lines[#lines + 1] = '<span class="cl"' .. (#lead > 0 and (' style="--ind:' .. #lead .. 'ch"') or "") .. ">" .. text .. "</span>"
    end
    h[#h + 1] = '<pre class="chunk-code"><code>' .. table.concat(lines) .. "</code></pre>"
    local x = {}
    local u = uses[d.name]
    if u and #u > 0 then
      local links = {}
      for _, n in ipairs(u) do
        links[#links + 1] = chunk_link(n, "&#x27E8;" .. html_escape(name_of[n]) .. " " .. n .. "&#x27E9;")
      end
      x[#x + 1] = "Used in " .. table.concat(links, ", ") .. "."
    else
      x[#x + 1] = 'Root chunk: tangled into the file <code>' .. html_escape(d.name) .. "</code>."
    end
    local others = {}
    for _, n in ipairs(all_defs[d.name]) do
      if n ~= d.num then others[#others + 1] = chunk_link(n, tostring(n)) end
    end
    if #others > 0 then
      x[#x + 1] = (is_first and "Continued in " or "Also defined in ") .. table.concat(others, ", ") .. "."
    end
    h[#h + 1] = '<div class="chunk-xref">' .. table.concat(x, " ") .. "</div></div>"
    return table.concat(h, "\n")
  end

  doc.blocks = doc.blocks:walk({
    CodeBlock = function(cb)
      local idx = cb.attributes["book-chunk-index"]
      if not idx then return nil end
      local out = {}
      for _, d in ipairs(blocks[tonumber(idx)]) do out[#out + 1] = render(d) end
      return pandoc.RawBlock("html", table.concat(out, "\n"))
    end
  })
  return nhere, nrefs, nunres
end

------------------------------------------------------------------ images
-- The revision in the header of a figure's data file (data/TIER/NAME.tsv), or "".
local function figure_revision(datadir, name)
  local f = io.open(pandoc.path.join({ datadir, name .. ".tsv" }), "r")
  if not f then return "" end
  for line in f:lines() do
    local r = line:match("^# revision: (%S+)")
    if r then f:close(); return r end
    if not line:match("^#") then break end
  end
  f:close()
  return ""
end

-- A figure keeps the tier its path names (figures/TIER/NAME): the quality
-- being built is taken from book-fig, another tier (the committed paper
-- figures) from where the path points, so a page never shows a quick figure
-- where the prose names a paper one.  Its caption gets the tier and the
-- revision of its data: a page that mixes tiers says so at every figure.
local function image_pass(doc, source, out, fig, quality, datadir)
  local srcdir = pandoc.path.directory(source)
  local copied = {}
  local function place(src)
    if src:match("^%a[%w+.-]*:") or src:match("^/") then return src, nil end
    local p = pandoc.path.normalize(pandoc.path.join({ srcdir, src }))
    local tier, rel = p:match("figures/([^/]+)/(.+)$")
    local from, to
    if rel and tier ~= quality then
      from, to = "figures/" .. tier .. "/" .. rel, "figures/" .. tier .. "/" .. rel
    elseif rel and fig ~= "" then
      from, to = pandoc.path.join({ fig, rel }), "figures/" .. tier .. "/" .. rel
    else
      from, to = p, "assets/" .. p:gsub("^[./]*", ""):gsub("/", "_")
    end
    if not copied[to] then
      if not copy_file(from, pandoc.path.join({ out, to })) then
        io.stderr:write("book.lua: " .. source .. ": image " .. src .. " (" .. from .. ") does not exist\n")
      end
      copied[to] = true
    end
    local svg_from = from:gsub("%.png$", ".svg")
    local svg_to = nil
    if svg_from ~= from and file_exists(svg_from) then
      svg_to = to:gsub("%.png$", ".svg")
      if not copied[svg_to] then copy_file(svg_from, pandoc.path.join({ out, svg_to })); copied[svg_to] = true end
    end
    return to, svg_to
  end
  doc.blocks = doc.blocks:walk({
    Para = function(para)
      -- a paragraph holding only an image is a figure: add the SVG link
      if #para.content == 1 and para.content[1].t == "Image" then
        local img = para.content[1]
        local tier, name = img.src:match("figures/([^/]+)/([^/]+)%.png$")
        local to, svg = place(img.src)
        img.src = to
        if tier then
          local rev = figure_revision(tier == quality and datadir or ("data/" .. tier), name)
          img.caption:insert(pandoc.Str(" [" .. tier .. " tier" .. (rev ~= "" and (", revision " .. rev) or "") .. "]"))
        end
        if svg then
          return pandoc.Div({ pandoc.Para({ img }),
            pandoc.Para({ pandoc.Link({ pandoc.Str("Vector version (SVG)") }, svg) }) },
            pandoc.Attr("", { "book-figure" }))
        end
        return pandoc.Div({ pandoc.Para({ img }) }, pandoc.Attr("", { "book-figure" }))
      end
      return nil
    end,
  })
  doc.blocks = doc.blocks:walk({
    Image = function(img)
      if img.src:match("^figures/") or img.src:match("^assets/") then return nil end
      img.src = place(img.src)
      return img
    end,
  })
end

------------------------------------------------------------------ checks
local function read_checks(paths)
  local rows = {}
  for _, p in ipairs(paths) do
    local f = io.open(p, "r")
    if not f then
      io.stderr:write("book.lua: check table " .. p .. " does not exist\n")
      rows[#rows + 1] = { table = p, missing = true }
    else
      for line in f:lines() do
        if not line:match("^#") and line ~= "" then
          local c = {}
          for field in (line .. "\t"):gmatch("(.-)\t") do c[#c + 1] = field end
          rows[#rows + 1] = { table = pandoc.path.filename(p):gsub("%.tsv$", ""),
            id = c[1] or "", label = c[2] or "", what = c[3] or "", computed = c[4] or "",
            reference = c[5] or "", tol = c[6] or "", status = c[7] or "" }
        end
      end
      f:close()
    end
  end
  return rows
end

local function fmt_num(s)
  local n = tonumber(s)
  if n then return string.format("%.10g", n) end
  return s
end

local function row_id(r) return "check-" .. r.id:gsub("[^%w_%-%.]", "-") end

-- the paper tier's status beside a preview tier's: marked when it differs
local function paper_cell(status, here)
  if not status then return '<td class="paper-status differs" title="not in the paper tier">none</td>' end
  return '<td class="paper-status' .. (status ~= here and ' differs" title="the paper tier differs"' or '"') .. ">"
    .. html_escape(status) .. "</td>"
end

-- The table of check rows, as one Plain block of raw HTML around the
-- "what" cells, which what_inlines(text) sets (their symbols as math).
-- paper (optional): the paper tier's status of each row id, shown in a
-- column of its own beside a preview tier's status.
local function checks_table(rows, what_inlines, paper)
  local out = pandoc.List()
  local h = { '<table class="checks">', "<thead><tr><th>status</th>" .. (paper and "<th>paper tier</th>" or "")
    .. "<th>check</th><th>paper label</th><th>what</th>"
    .. '<th class="num">computed</th><th class="num">reference</th><th class="num">tolerance</th></tr></thead><tbody>' }
  -- long check ids may break after their dots
  local function breakable(id) return (html_escape(id):gsub("%.", ".<wbr>")) end
  for _, r in ipairs(rows) do
    if r.missing then
      h[#h + 1] = '<tr class="status-FAIL"><td class="status">FAIL</td><td colspan="' .. (paper and 7 or 6) .. '">check table ' .. html_escape(r.table) .. " is missing</td></tr>"
    else
      h[#h + 1] = '<tr class="status-' .. html_escape(r.status) .. '" id="' .. row_id(r) .. '">'
        .. '<td class="status">' .. html_escape(r.status) .. "</td>"
        .. (paper and paper_cell(paper[r.id], r.status) or "")
        .. "<td class=\"check-id\"><code>" .. breakable(r.id) .. "</code></td><td class=\"check-label\"><code>" .. html_escape(r.label) .. "</code></td>"
        .. "<td class=\"check-what\">"
      out:insert(pandoc.RawInline("html", table.concat(h, "\n")))
      out:extend(what_inlines(r.what))
      h = { "</td><td class=\"num\">" .. html_escape(fmt_num(r.computed))
        .. "</td><td class=\"num\">" .. html_escape(fmt_num(r.reference)) .. "</td><td class=\"num\">"
        .. html_escape(r.tol) .. "</td></tr>" }
    end
  end
  h[#h + 1] = "</tbody></table>"
  out:insert(pandoc.RawInline("html", table.concat(h, "\n")))
  return pandoc.Plain(out)
end

local function status_counts(rows)
  local n = { PASS = 0, FAIL = 0, ERRATUM = 0, INFO = 0 }
  local total = 0
  for _, r in ipairs(rows) do
    if not r.missing then
      total = total + 1
      n[r.status] = (n[r.status] or 0) + 1
    end
  end
  return string.format("%d checks: %d PASS, %d ERRATUM, %d INFO, %d FAIL", total, n.PASS, n.ERRATUM, n.INFO, n.FAIL)
end

------------------------------------------------------------------ labels
-- The labels in order of first appearance; the first prose mention (an
-- inline code span or plain text) gets an anchor.
local function label_pass(doc, seen)
  local function note(lab)
    if not seen.set[lab] then seen.set[lab] = true; seen.list[#seen.list + 1] = lab end
  end
  -- order of appearance over the whole text, code included
  doc.blocks:walk({
    Code = function(c) for lab in c.text:gmatch(LABEL) do note(lab) end end,
    CodeBlock = function(c) for lab in c.text:gmatch(LABEL) do note(lab) end end,
    Str = function(s) for lab in s.text:gmatch(LABEL) do note(lab) end end,
  })
  doc.blocks = doc.blocks:walk({
    Code = function(c)
      local lab = c.text:match("^" .. LABEL .. "$")
      if lab and not seen.anchor[lab] then
        seen.anchor[lab] = true
        c.attr = pandoc.Attr(anchor_id(lab), c.attr.classes, c.attr.attributes)
        return c
      end
    end,
  })
end

-- page: where the check table is ("" for this page, "SLUG.html" for the
-- last part of a chapter in parts).
local function label_box(seen, rows, page)
  local by_label = {}
  for _, r in ipairs(rows) do
    if not r.missing then
      for lab in r.label:gmatch(LABEL) do
        if not by_label[lab] then by_label[lab] = {} end
        table.insert(by_label[lab], r)
        if not seen.set[lab] then seen.set[lab] = true; seen.list[#seen.list + 1] = lab end
      end
    end
  end
  if #seen.list == 0 and #rows == 0 then return nil end
  local items = {}
  for _, lab in ipairs(seen.list) do
    local s = seen.anchor[lab] and ('<a href="#' .. anchor_id(lab) .. '"><code>' .. lab .. "</code></a>")
      or ("<code>" .. lab .. "</code>")
    local rs = by_label[lab]
    if rs then
      s = s .. ' <a class="eq-checks" href="' .. page .. '#' .. row_id(rs[1]) .. '">' .. #rs .. (#rs == 1 and " check" or " checks") .. "</a>"
    end
    items[#items + 1] = "<li>" .. s .. "</li>"
  end
  local h = { '<nav class="eq-box" aria-label="paper equations">',
    "<p><strong>Paper equations cited in this chapter</strong> (labels of the paper's LaTeX source; each links to its first mention, and to its check rows):</p>",
    '<ul class="eq-list">' .. table.concat(items, "\n") .. "</ul>" }
  if #rows > 0 then
    h[#h + 1] = '<p class="eq-summary"><a href="' .. page .. '#equation-checks">Equation checks</a>: ' .. status_counts(rows) .. ".</p>"
  end
  h[#h + 1] = "</nav>"
  return table.concat(h, "\n")
end

------------------------------------------------------------------ math
-- texmath 0.12 (pandoc 2.17) cannot read the old font switches {\rm x},
-- {\bf x}, {\it x}, ... that GitHub's MathJax accepts: rewrite them as
-- \mathrm{x}, ... so that they render as MathML too.
local FONTS = { rm = "mathrm", bf = "mathbf", it = "mathit", sf = "mathsf", tt = "mathtt", cal = "mathcal" }
-- texmath 0.12 also makes every bare ( ) a stretchy fence, so that Chromium
-- stretches the parentheses of Gamma(d/2) over a neighbouring fraction or
-- exponent.  TeX's bare parentheses do not stretch: write them as {(} {)},
-- which texmath emits with stretchy="false"; \left( \right) \bigl( ...
-- keep their meaning, and text arguments (\text{...}) are left alone.
local SIZED = { left = 1, right = 1, middle = 1, big = 1, Big = 1, bigg = 1, Bigg = 1,
  bigl = 1, bigr = 1, Bigl = 1, Bigr = 1, biggl = 1, biggr = 1, Biggl = 1, Biggr = 1 }
local TEXT = { text = 1, textrm = 1, textit = 1, textbf = 1, mbox = 1, mathrm = 1, operatorname = 1 }
local function unfence(t)
  local out, i, n = {}, 1, #t
  while i <= n do
    local c = t:sub(i, i)
    if c == "\\" then
      local cmd = t:match("^\\(%a+)", i)
      if cmd then
        local j = i + #cmd + 1
        local k = t:match("^%s*()", j)
        local nxt = t:sub(k, k)
        if SIZED[cmd] and (nxt == "(" or nxt == ")") then
          out[#out + 1] = t:sub(i, k); i = k + 1
        elseif TEXT[cmd] and nxt == "{" then
          local depth, e = 0, k
          while e <= n do
            local ch = t:sub(e, e)
            if ch == "{" then depth = depth + 1 elseif ch == "}" then depth = depth - 1; if depth == 0 then break end end
            e = e + 1
          end
          out[#out + 1] = t:sub(i, e); i = e + 1
        else
          out[#out + 1] = t:sub(i, j - 1); i = j
        end
      else
        out[#out + 1] = t:sub(i, i + 1); i = i + 2
      end
    elseif c == "(" or c == ")" then
      out[#out + 1] = "{" .. c .. "}"; i = i + 1
    else
      out[#out + 1] = c; i = i + 1
    end
  end
  return table.concat(out)
end

local function math_pass(doc)
  local n = 0
  doc.blocks = doc.blocks:walk({
    Math = function(m)
      local t = m.text:gsub("{\\(%a+)%s+([^{}]*)}", function(f, x)
        if FONTS[f] then n = n + 1; return "\\" .. FONTS[f] .. "{" .. x .. "}" end
      end)
      t = unfence(t)
      if t ~= m.text then m.text = t; return m end
    end,
  })
  return n
end

------------------------------------------------------------------ notation
-- The check rows (and so the report page, written by src/report.sh from
-- them) and some figure captions write their symbols in ASCII: "f1^(c)",
-- "chi^2/dof", "alpha = 0.85", "k_m", "M^{-1}Q", "L1 x 1".  notation_pass
-- sets each such word as mathematics, the way the chapters' prose writes it:
-- a word is translated only when all of it is a symbol this grammar knows
-- (a Greek name or one letter, digits or _x as subscript, ^x as superscript,
-- * as a star), so a row id (rep.fig1.chi2), a label (eq:f1c), a file name
-- or an English word is left as written.
local GREEK = { alpha = "\\alpha", beta = "\\beta", gamma = "\\gamma", delta = "\\delta", eps = "\\epsilon",
  epsilon = "\\epsilon", zeta = "\\zeta", eta = "\\eta", theta = "\\theta", kappa = "\\kappa", lambda = "\\lambda",
  mu = "\\mu", nu = "\\nu", xi = "\\xi", pi = "\\pi", rho = "\\rho", sigma = "\\sigma", tau = "\\tau", phi = "\\phi",
  chi = "\\chi", psi = "\\psi", omega = "\\omega", Gamma = "\\Gamma", Delta = "\\Delta", Lambda = "\\Lambda",
  Sigma = "\\Sigma", Phi = "\\Phi", Omega = "\\Omega", perp = "\\perp" }
-- the entries of the structure factor, written as two names: rho_phi is ρφ
local ENTRY = { rho = 1, phi = 1, eps = 1, perp = 1 }
-- one Latin letter stands for a symbol only where the paper has one
local LETTER = { V = 1, f = 1, k = 1, K = 1, L = 1, n = 1, N = 1, d = 1, u = 1, v = 1, x = 1, s = 1, S = 1, P = 1, T = 1,
  D = 1, M = 1, A = 1, Q = 1, c = 1, a = 1, h = 1, g = 1, p = 1, m = 1, e = 1 }
-- whole words with a fixed meaning
local WORDS = { ["M^{-1}Q"] = "M^{-1}Q", ["M^-1"] = "M^{-1}", ["A^T"] = "A^{\\mathsf T}", sqrt2 = "\\sqrt2" }
-- digits after a base are a subscript (f1, k0, L2, zeta0, lambda5) but for
-- these, where they are a tag of the rows (d2, a1, alpha2: d = 2, alpha = 1)
local NO_DIGITS = { d = 1, alpha = 1 }
local A_DIGITS = { ["2"] = 1, ["33"] = 1 } -- a2, a33: the paper's coefficients

-- a base: a Greek name or one letter ("L" is the paper's script L)
local function nt_base(b)
  if GREEK[b] then return GREEK[b] end
  if #b == 1 and LETTER[b] then return (b == "L" or b == "V") and ("\\mathcal " .. b) or b end
  return nil
end

-- a subscript or superscript body: digits, a base, (c), {..}, a short tag
local function nt_script(x)
  if x:match("^%d+$") then return x end
  if x:match("^%(%a%)$") then return "{(}" .. x:sub(2, 2) .. "{)}" end
  local braced = x:match("^{(.*)}$")
  if braced and braced:match("^[-+%w]+$") then return braced end
  if x == "*" then return "*" end
  if GREEK[x] then return GREEK[x] end
  if x:match("^%a$") then return x end
  if x:match("^%a%a+$") and x:upper() == x then return "\\mathrm{" .. x .. "}" end -- kappa_CE
  if x == "end" or x == "min" or x == "max" then return "\\mathrm{" .. x .. "}" end
  return nil
end

-- one symbol: base, then digits or _sub, then ^sup, then *; nil if not one
local function nt_symbol(w)
  if WORDS[w] then return WORDS[w] end
  -- rho_phi, eps_eps: an entry of the structure factor
  local e1, e2 = w:match("^(%a+)_(%a+)$")
  if e1 and ENTRY[e1] and ENTRY[e2] then return GREEK[e1] .. GREEK[e2] end
  local base, rest = w:match("^(%a+)(.*)$")
  if not base then return nil end
  local b = nt_base(base)
  if not b then
    -- a letter and a Greek name run together are not one: k0, f1 handled below
    return nil
  end
  local sub, sup, star = nil, nil, false
  local digits = rest:match("^(%d+)")
  if digits then
    if NO_DIGITS[base] or (base == "a" and not A_DIGITS[digits]) then return nil end
    sub = digits; rest = rest:sub(#digits + 1)
  end
  if not sub and rest:sub(1, 1) == "_" then
    local x = rest:match("^_(%b{})") or rest:match("^_(%a+%d*)") or rest:match("^_(%d+)")
    if not x then return nil end
    rest = rest:sub(#x + 2)
    local y = nt_script(x)
    if not y then
      -- c_eps2: a Greek name and digits
      local g, d = x:match("^(%a+)(%d+)$")
      if g and GREEK[g] then y = GREEK[g] .. " " .. d else return nil end
    end
    sub = y
  end
  if rest:sub(1, 1) == "^" then
    local x = rest:match("^%^(%b())") or rest:match("^%^(%b{})") or rest:match("^%^(%-?%w+)")
    if not x then return nil end
    rest = rest:sub(#x + 2)
    local y = nt_script(x) or (x:match("^%-?%d+$") and x)
    if not y then return nil end
    sup = y
  end
  if rest == "*" then star = true; rest = "" end
  if rest ~= "" then return nil end
  if star then sup = sup and (sup .. "*") or "*" end
  local t = b
  if sub then t = t .. "_{" .. sub .. "}" end
  if sup then t = t .. "^{" .. sup .. "}" end
  return t
end

-- The symbol that starts at position i of s (a word start), as
-- (tex, its length), or nil: a product 4x1 or 1x1x3, an equation d=2, or a
-- symbol of nt_symbol.  One letter alone (d, k, a) is a symbol only where a
-- relation follows it, in the same text (d=2) or as the next word (d = 2).
local RELWORD = { ["in"] = 1, ["="] = 1, ["<"] = 1, [">"] = 1, ["<="] = 1, [">="] = 1, ["!="] = 1, ["~"] = 1 }
local function nt_at(s, i, next_word)
  for key, tex in pairs(WORDS) do
    if s:sub(i, i + #key - 1) == key and not s:sub(i + #key, i + #key):match("[%w_]") then return tex, #key end
  end
  local prod = s:match("^%d+x%d+[x%d]*", i)
  if prod and not s:sub(i + #prod, i + #prod):match("[%w_]") then return (prod:gsub("x", "\\times ")), #prod end
  local w = s:match("^%a[%w]*", i)
  if not w then return nil end
  local j = i + #w
  local sub = s:match("^_%b{}", j) or s:match("^_%w+", j)
  if sub then j = j + #sub end
  local sup = s:match("^%^%b()", j) or s:match("^%^%b{}", j) or s:match("^%^%-?%w+", j)
  if sup then j = j + #sup end
  if s:sub(j, j) == "*" then j = j + 1 end
  local word = s:sub(i, j - 1)
  if s:sub(j, j):match("[%w_]") then return nil end
  if #word == 1 then
    local rest = s:sub(j)
    local eq = rest:match("^=([%d.]*%d)")
    if LETTER[word] and eq then return word .. "=" .. eq, #word + 1 + #eq end
    if not (rest == "" and next_word and RELWORD[next_word]) and not rest:match("^[<>=]") then return nil end
  end
  local tex = nt_symbol(word)
  if tex then return tex, #word end
  return nil
end

-- One text (a Str) as inlines: its symbols as math, the rest as text.  A
-- text holding a row id, a label or a file name (a dot or colon inside a
-- word: rep.fig1.chi2, eq:f1c, ed.tsv) is left whole.
local function nt_text(s, next_word)
  if s:find("[%w_][.:][%a_]") then return nil end
  local out, text, i, n, any = pandoc.List(), {}, 1, #s, false
  while i <= n do
    local prev = i > 1 and s:sub(i - 1, i - 1) or ""
    local tex, len = nil, nil
    if not prev:match("[%w_^{}*'\\]") then tex, len = nt_at(s, i, next_word) end
    if tex then
      if #text > 0 then out:insert(pandoc.Str(table.concat(text))); text = {} end
      out:insert(pandoc.Math("InlineMath", tex))
      i = i + len; any = true
    else
      text[#text + 1] = s:sub(i, i); i = i + 1
    end
  end
  if not any then return nil end
  if #text > 0 then out:insert(pandoc.Str(table.concat(text))) end
  return out
end

local RELATION = { ["<="] = "\\le", [">="] = "\\ge", ["!="] = "\\ne" }

local function notation_inlines(ils)
  local out = pandoc.List()
  for i = 1, #ils do
    local x = ils[i]
    local done = false
    if x.t == "Str" then
      local nxt = ils[i + 1] and ils[i + 1].t == "Space" and ils[i + 2] and ils[i + 2].t == "Str" and ils[i + 2].text or nil
      if RELATION[x.text] then
        out:insert(pandoc.Math("InlineMath", RELATION[x.text])); done = true
      elseif x.text == "-" then -- a minus sign between two words: f1 - f2
        out:insert(pandoc.Str("\u{2212}")); done = true
      else
        local r = nt_text(x.text, nxt)
        if r then out:extend(r); done = true end
      end
    end
    if not done then out:insert(x) end
  end
  return out
end

-- kind "report": every text of the page; any page: the figure captions.
local function notation_pass(doc, kind)
  if kind == "report" then
    doc.blocks = doc.blocks:walk({ Inlines = notation_inlines })
  else
    doc.blocks = doc.blocks:walk({
      Image = function(img) img.caption = notation_inlines(img.caption); return img end,
    })
  end
end

------------------------------------------------------------------ printed numbers
-- A label of the paper in a code span (`eq:f1c`, `appen:3`) is shown as the
-- number the published paper prints ("Eq. (71)", "Appendix C"), read from
-- tests/paper-numbers.tsv (src/paper-numbers.sh); the label stays as the
-- tooltip and keeps the span's anchor.
local NUMBERS = nil
local function paper_numbers()
  if NUMBERS then return NUMBERS end
  NUMBERS = {}
  local f = io.open("tests/paper-numbers.tsv", "r")
  if f then
    for line in f:lines() do
      local lab, num = line:match("^([^#\t][^\t]*)\t(.+)$")
      if lab then NUMBERS[lab] = num end
    end
    f:close()
  end
  return NUMBERS
end

-- A label the prose already introduces with its word ("Eq. `eq:f1c`",
-- "Eqs. `eq:cw`, `eq:cep1`", "Fig. `fig:1`") shows its number without the
-- word ("Eq. (71)", not "Eq. Eq. (71)"); a bare label shows the word too.
local function number_pass(doc)
  local nums = paper_numbers()
  local words = { ["Eq."] = "Eq.", ["Eqs."] = "Eq.", ["Equation"] = "Eq.", ["Equations"] = "Eq.",
                  ["Fig."] = "Fig.", ["Figs."] = "Fig.", ["Sec."] = "Sec.", ["Section"] = "Sec.",
                  ["Appendix"] = "Appendix" }
  doc.blocks = doc.blocks:walk({
    Inlines = function(ils)
      local word = nil -- the word the last Str introduced, while a list of labels runs
      for i = 1, #ils do
        local x = ils[i]
        if x.t == "Str" then
          local w = x.text:match("([%a.]+)$")
          if w and words[w] then word = words[w]
          elseif not (x.text == "," or x.text == "and" or x.text == "or" or x.text == "–") then word = nil end
        elseif x.t == "Code" then
          local num = nums[x.text]
          if num then
            local shown = num
            if word and num:sub(1, #word + 1) == word .. " " then shown = num:sub(#word + 2) end
            local attr = pandoc.Attr(x.attr.identifier, { "paper-label" }, { title = x.text })
            ils[i] = pandoc.Span({ pandoc.Str(shown) }, attr)
          else
            word = nil
          end
        elseif x.t ~= "Space" and x.t ~= "SoftBreak" then
          word = nil
        end
      end
      return ils
    end,
  })
end

------------------------------------------------------------------ sections
-- "## 6.9 Title {#sec:ed-pressure}" in chapters/SLUG.md: sec:ed-pressure is
-- section 6.9 on the page SLUG.html.  The chapters are the .md files beside
-- the page's source, and chapters/*.md (for the index and the report, whose
-- sources are generated elsewhere).
local function section_labels(source)
  if SECTIONS then return SECTIONS end
  SECTIONS = {}
  local dir = pandoc.path.directory(source)
  local p = io.popen("ls '" .. dir:gsub("'", "'\\''") .. "'/*.md chapters/*.md 2>/dev/null")
  for path in p:lines() do
    local slug = path:match("([^/]+)%.md$")
    local fence = false
    for line in io.lines(path) do
      if line:match("^```") then fence = not fence
      elseif not fence then
        local num, lab = line:match("^## ([%d.]+) .*{#(sec:[%w_%-]+)}%s*$")
        if num then SECTIONS[lab] = { slug = slug, num = num } end
      end
    end
  end
  p:close()
  return SECTIONS
end

-- @sec:label becomes the section's number, linked; an unknown label is
-- left as written and counted (the chapter lint names it).
local function section_pass(doc, source)
  local secs = section_labels(source)
  local here = source:match("([^/]+)%.md$")
  local unknown = 0
  doc.blocks = doc.blocks:walk({
    -- a link written [text](#sec:label) goes to the page the section is on
    Link = function(l)
      local lab = l.target:match("^#(sec:[%w_%-]+)$")
      if not lab then return nil end
      local s = secs[lab]
      if not s then unknown = unknown + 1; return nil end
      if s.slug ~= here then l.target = s.slug .. ".html#" .. lab end
      return l
    end,
    Cite = function(c)
      local out = {}
      for i, cit in ipairs(c.citations) do
        local s = secs[cit.id]
        if not s then unknown = unknown + 1; return nil end
        if i > 1 then out[#out + 1] = pandoc.Str(", ") end
        local href = (s.slug == here and "" or s.slug .. ".html") .. "#" .. cit.id
        out[#out + 1] = pandoc.Link({ pandoc.Str(s.num) }, href, "", pandoc.Attr("", { "section-ref" }))
      end
      return out
    end,
  })
  if unknown > 0 then
    io.stderr:write(string.format("book.lua: %s: %d unknown section labels\n", source, unknown))
  end
end

------------------------------------------------------------------ main
function Pandoc(doc)
  local meta = doc.meta
  local kind = meta_string(meta, "book-kind")
  local source = meta_string(meta, "book-source")
  local out = meta_string(meta, "book-out")
  local fig = meta_string(meta, "book-fig")

  -- the title: the first level-1 heading
  local title_inlines = nil
  for i, b in ipairs(doc.blocks) do
    if b.t == "Header" and b.level == 1 then
      title_inlines = b.content
      meta.title = pandoc.MetaInlines(b.content)
      doc.blocks:remove(i)
      break
    end
  end

  math_pass(doc)
  local seen = { set = {}, list = {}, anchor = {} }
  if kind == "chapter" then label_pass(doc, seen) end
  local nchunks, nrefs, nunres = chunk_pass(doc, seen, source)
  local quality = meta_string(meta, "book-quality")
  local checks = split_ws(meta_string(meta, "book-checks"))
  local datadir = checks[1] and pandoc.path.directory(pandoc.path.directory(checks[1])) or ("data/" .. quality)
  image_pass(doc, source, out, fig, quality, datadir)

  number_pass(doc)
  notation_pass(doc, kind)
  section_pass(doc, source)
  if kind == "chapter" then
    local rows = read_checks(split_ws(meta_string(meta, "book-checks")))
    local here_checks = meta_string(meta, "book-checks-here") == "yes"
    local cpage = meta_string(meta, "book-checks-page")
    local box = label_box(seen, rows, (here_checks or cpage == "") and "" or (cpage .. ".html"))
    if box then doc.blocks:insert(1, pandoc.RawBlock("html", box)) end
    if #rows > 0 and here_checks then
      doc.blocks:insert(pandoc.Header(2, { pandoc.Str("Equation"), pandoc.Space(), pandoc.Str("checks") },
        pandoc.Attr("equation-checks")))
      -- a tier other than paper previews it: the paper tier's status of
      -- each row stands beside it, and the page says how many differ
      local paper = nil
      if quality ~= "paper" then
        local ps = {}
        for _, p in ipairs(split_ws(meta_string(meta, "book-checks"))) do
          ps[#ps + 1] = "data/paper/checks/" .. pandoc.path.filename(p)
        end
        paper = {}
        local prows = {}
        for _, r in ipairs(read_checks(ps)) do
          if not r.missing then paper[r.id] = r.status; prows[#prows + 1] = r end
        end
        local differ = 0
        for _, r in ipairs(rows) do
          if not r.missing and paper[r.id] ~= r.status then differ = differ + 1 end
        end
        doc.blocks:insert(pandoc.Para({ pandoc.Str("The rows of the check tables of this chapter at the " .. quality
          .. " tier (" .. status_counts(rows) .. "), as "), pandoc.Code("make check"),
          pandoc.Str(" reads them: a preview of the paper tier, which the prose quotes (" .. status_counts(prows)
            .. "). The column paper tier gives each row's status there; " .. differ
            .. (differ == 1 and " row differs" or " rows differ") .. " (marked). The full report is "),
          pandoc.Link({ pandoc.Str("paper.md") }, "paper.html"), pandoc.Str(".") }))
      else
        doc.blocks:insert(pandoc.Para({ pandoc.Str("The rows of the check tables of this chapter at the " .. quality
          .. " tier (" .. status_counts(rows) .. "), as "), pandoc.Code("make check"),
          pandoc.Str(" reads them; the full report is "), pandoc.Link({ pandoc.Str("paper.md") }, "paper.html"),
          pandoc.Str(".") }))
      end
      doc.blocks:insert(checks_table(rows, function(text)
        local ils = pandoc.List()
        for w in text:gmatch("%S+") do
          if #ils > 0 then ils:insert(pandoc.Space()) end
          ils:insert(pandoc.Str(w))
        end
        return notation_inlines(ils)
      end, paper))
    end
  end

  -- every <math> the page will hold: body, title, navigation (top and bottom)
  local nmath = 0
  local function count(m) nmath = nmath + 1 end
  doc.blocks:walk({ Math = count })
  -- the table of contents (page.sh: pandoc --toc, level 1 and 2) repeats
  -- the headings' math
  for _, b in ipairs(doc.blocks) do
    if b.t == "Header" and b.level <= 2 then pandoc.Para(b.content):walk({ Math = count }) end
  end
  if title_inlines then pandoc.Para(title_inlines):walk({ Math = count }) end
  -- navigation titles are Markdown (a chapter title may hold math); each
  -- is shown twice, above and below the page
  for _, key in ipairs({ "book-prev-title", "book-next-title" }) do
    local t = meta_string(meta, key)
    if t ~= "" then
      local blocks = pandoc.read(t, "markdown").blocks
      if #blocks > 0 and blocks[1].content then
        meta[key] = pandoc.MetaInlines(blocks[1].content)
        pandoc.Para(blocks[1].content):walk({ Math = function() nmath = nmath + 2 end })
      end
    end
  end
  meta["book-math"] = tostring(nmath)
  meta["book-chunks"] = tostring(nchunks)
  meta["book-chunk-refs"] = tostring(nrefs)
  if nunres > 0 then
    io.stderr:write(string.format("book.lua: %s: %d unresolved chunk references\n", source, nunres))
  end
  doc.meta = meta
  return doc
end
