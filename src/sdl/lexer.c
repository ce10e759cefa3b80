/* Raw tokens: numbers, words, strings, directives (#word), punctuation.
 * Comments (// and nested block comments) and white space are skipped. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sdl/sdl_internal.h"

static void advance(rt__sdl_pos *p, const char *s, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (s[p->off] == '\n') {
            p->line++;
            p->col = 1;
        } else {
            p->col++;
        }
        p->off++;
    }
}

static void skip_space(rt__sdl_ctx *c, rt__sdl_pos *p, const char *s)
{
    for (;;) {
        char ch = s[p->off];
        if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v') {
            advance(p, s, 1);
        } else if (ch == '/' && s[p->off + 1] == '/') {
            while (s[p->off] != '\0' && s[p->off] != '\n')
                advance(p, s, 1);
        } else if (ch == '/' && s[p->off + 1] == '*') {
            rt__sdl_token at;
            int depth = 0;
            memset(&at, 0, sizeof at);
            at.file = p->file; at.line = p->line; at.col = p->col;
            do {
                if (s[p->off] == '\0')
                    rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, &at, "unterminated comment");
                if (s[p->off] == '/' && s[p->off + 1] == '*') {
                    depth++;
                    advance(p, s, 2);
                } else if (s[p->off] == '*' && s[p->off + 1] == '/') {
                    depth--;
                    advance(p, s, 2);
                } else {
                    advance(p, s, 1);
                }
            } while (depth > 0);
        } else {
            return;
        }
    }
}

static int is_word_start(char ch) { return isalpha((unsigned char)ch) || ch == '_'; }
static int is_word(char ch) { return isalnum((unsigned char)ch) || ch == '_'; }

void rt__sdl_lex(rt__sdl_ctx *c, rt__sdl_pos *p, rt__sdl_token *t)
{
    const char *s = c->files[p->file]->text;
    char ch;
    size_t start;
    skip_space(c, p, s);
    memset(t, 0, sizeof *t);
    t->file = p->file;
    t->line = p->line;
    t->col = p->col;
    start = p->off;
    t->text = s + start;
    ch = s[start];
    if (ch == '\0') {
        t->kind = TK_EOF;
        return;
    }
    if (isdigit((unsigned char)ch) || (ch == '.' && isdigit((unsigned char)s[start + 1]))) {
        size_t n = start;
        char *end;
        while (isdigit((unsigned char)s[n])) n++;
        if (s[n] == '.') {
            n++;
            while (isdigit((unsigned char)s[n])) n++;
        }
        if ((s[n] == 'e' || s[n] == 'E') &&
            (isdigit((unsigned char)s[n + 1]) ||
             ((s[n + 1] == '+' || s[n + 1] == '-') && isdigit((unsigned char)s[n + 2])))) {
            n += 2;
            while (isdigit((unsigned char)s[n])) n++;
        }
        t->kind = TK_NUMBER;
        t->num = strtod(s + start, &end);
        if (end != s + n) /* locale oddities: parse the digits ourselves */
            t->num = atof(s + start);
        t->len = (int)(n - start);
        advance(p, s, n - start);
        return;
    }
    if (is_word_start(ch)) {
        size_t n = start;
        while (is_word(s[n])) n++;
        t->kind = TK_IDENT;
        t->len = (int)(n - start);
        t->kw = rt__sdl_keyword(c->kw_slots, s + start, t->len);
        advance(p, s, n - start);
        return;
    }
    if (ch == '#') {
        size_t n = start + 1;
        while (s[n] == ' ' || s[n] == '\t') n++;
        if (!is_word_start(s[n]))
            rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, t, "expected a directive name after '#'");
        {
            size_t w = n;
            while (is_word(s[w])) w++;
            t->kind = TK_DIRECTIVE;
            t->text = s + n;
            t->len = (int)(w - n);
            t->kw = rt__sdl_directive(s + n, t->len);
            advance(p, s, w - start);
        }
        return;
    }
    if (ch == '"') {
        size_t n = start + 1;
        while (s[n] != '"') {
            if (s[n] == '\0' || s[n] == '\n')
                rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, t, "unterminated string");
            if (s[n] == '\\' && s[n + 1] != '\0' && s[n + 1] != '\n')
                n++;
            n++;
        }
        n++;
        t->kind = TK_STRING;
        t->len = (int)(n - start);
        advance(p, s, n - start);
        return;
    }
    if ((ch == '<' || ch == '>' || ch == '!') && s[start + 1] == '=') {
        t->kind = ch == '<' ? TK_LE : ch == '>' ? TK_GE : TK_NE;
        t->len = 2;
        advance(p, s, 2);
        return;
    }
    if (strchr("{}()<>,;=+-*/.?:!&|[]", ch) != NULL) {
        t->kind = (unsigned char)ch;
        t->len = 1;
        advance(p, s, 1);
        return;
    }
    t->len = 1;
    if (isprint((unsigned char)ch))
        rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, t, "unexpected character '%c'", ch);
    rt__sdl_fail(c, RT_SDL_ERR_SYNTAX, t, "unexpected byte 0x%02x", (unsigned)(unsigned char)ch);
}

const char *rt__sdl_describe(const rt__sdl_token *t, char *buf, size_t size)
{
    int len = t->len > 40 ? 40 : t->len;
    switch (t->kind) {
    case TK_EOF:
        snprintf(buf, size, "end of file");
        break;
    case TK_NUMBER:
        snprintf(buf, size, "number %.*s", len, t->text);
        break;
    case TK_STRING:
        snprintf(buf, size, "string %.*s", len, t->text);
        break;
    case TK_DIRECTIVE:
        snprintf(buf, size, "'#%.*s'", len, t->text);
        break;
    case TK_IDENT:
        snprintf(buf, size, "'%.*s'", len, t->text);
        break;
    default:
        snprintf(buf, size, "'%.*s'", len, t->text);
        break;
    }
    return buf;
}
