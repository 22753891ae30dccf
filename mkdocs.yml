site_name: 万向锁 · Gimbal Lock, live
site_description: 欧拉角与万向锁的交互式讲解：矩阵由浏览器里的 numpy 实时计算
site_url: ""
strict: true
use_directory_urls: true

theme:
  name: material
  custom_dir: overrides  # 404.html in both languages
  language: zh
  font: false  # no fonts from elsewhere: the system fonts are used
  features:
    - content.code.copy
    - navigation.footer  # previous / next links between the pages
    - navigation.sections
    - navigation.top
    - toc.follow
  palette:
    - media: "(prefers-color-scheme: light)"
      scheme: default
      primary: indigo
      accent: deep orange
      toggle:
        icon: material/weather-night
        name: 切换到深色模式
    - media: "(prefers-color-scheme: dark)"
      scheme: slate
      primary: indigo
      accent: deep orange
      toggle:
        icon: material/weather-sunny
        name: 切换到浅色模式

# The note's article is one page; what goes beyond it is a set of companion pages, in reading order.
nav:
  - index.md
  - article.md
  - 原笔记之外:
      - recovery.md
      - interpolation.md
      - no-escape.md
      - conventions.md
      - lock-flight.md

plugins:
  - search:
      lang: [zh, en]
      separator: '[\s\u200b\-]'
  - i18n:
      docs_structure: suffix
      fallback_to_default: false
      reconfigure_material: true
      reconfigure_search: true
      languages:
        - locale: zh
          default: true
          name: 中文
          build: true
        - locale: en
          name: English
          build: true
          site_name: Gimbal Lock, live
          nav_translations:
            原笔记之外: Beyond the note
          site_description: Euler angles and gimbal lock, with every matrix recomputed live by numpy in your browser
          theme:
            palette:
              - media: "(prefers-color-scheme: light)"
                scheme: default
                primary: indigo
                accent: deep orange
                toggle:
                  icon: material/weather-night
                  name: Switch to dark mode
              - media: "(prefers-color-scheme: dark)"
                scheme: slate
                primary: indigo
                accent: deep orange
                toggle:
                  icon: material/weather-sunny
                  name: Switch to light mode

hooks:
  - hooks/widget_shortcodes.py
  - hooks/moved_anchors.py
  - hooks/math_prerender.py
  - hooks/table_wrap.py
  - hooks/vendor_assets.py
  - hooks/search_index.py
  - hooks/language_links.py
  - hooks/material_a11y.py
  - hooks/palette_switch.py
  - hooks/csp.py
  - hooks/subresource_integrity.py

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.details
  - pymdownx.superfences

extra_css:
  - assets/math/temml.css
  - assets/stylesheets/math.css
  - assets/widgets/widgets.css
  - assets/stylesheets/rendering.css

extra_javascript:
  - assets/javascripts/reader-place.js
  - assets/javascripts/palette-switch.js
  - assets/javascripts/scroll-stops.js

watch:
  - widgets
  - hooks
