# Publish the static site (scripts/build-site.sh, the script scripts/test.sh checks) on GitHub
# Pages. Settings > Pages > Source: "GitHub Actions". The site works under the project's
# sub-path (https://OWNER.github.io/heelwave/): every URL in it is relative.
name: pages
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: read
  pages: write
  id-token: write
concurrency:
  group: pages
  cancel-in-progress: false
jobs:
  build:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/cache@v4
        with:
          path: |
            ~/.cargo/bin/wasm-bindgen*
            ~/.cargo/registry
            target
          key: site-${{ hashFiles('Cargo.lock', 'wasm-pack.toml') }}
      - run: ./scripts/build-site.sh dist/site
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist/site
  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
